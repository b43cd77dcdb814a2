/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * The library's own PCD reader and writer against PCL's (pcl::PCDWriter, pcl::io::loadPCDFile,
 * pcl::io::savePCDFileBinary), which they replace: the same points, bit for bit, from files
 * PCL writes in every encoding, and the same bytes written. Then truncated and corrupt data.
 */
#include "io/io_test_utils.h"

#include <pcl_l1skeleton/io/cloud_formats.h>
#include <pcl_l1skeleton/io/cloud_io.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>
#include <pcl/pcl_config.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

using pcl::l1skeleton::io::readPointCloud;
using pcl::l1skeleton::io::readPointCloudFromBuffer;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Field = pcl::PCLPointField;

namespace
{
enum class Encoding
{
  Ascii,
  Binary,
  Compressed
};

const char*
nameOf(Encoding encoding)
{
  if (encoding == Encoding::Ascii)
    return "ascii";
  return encoding == Encoding::Binary ? "binary" : "binary_compressed";
}

/** The name of a FieldSpec that is no field, but count bytes of padding. */
const std::string kGap = "<gap>";

struct FieldSpec
{
  std::string name;
  std::uint8_t datatype;
  std::uint32_t count;
};

template <typename T>
void
put(std::uint8_t* at, T value)
{
  std::memcpy(at, &value, sizeof(T));
}

/** Writes value in a float datatype, a random value of its range in an integer one. */
void
putValue(std::uint8_t* at, std::uint8_t datatype, double value, std::mt19937_64& rng)
{
  switch (datatype) {
  case Field::FLOAT32:
    put(at, static_cast<float>(value));
    break;
  case Field::FLOAT64:
    put(at, value);
    break;
  case Field::INT8:
    put(at, static_cast<std::int8_t>(rng()));
    break;
  case Field::UINT8:
    put(at, static_cast<std::uint8_t>(rng()));
    break;
  case Field::INT16:
    put(at, static_cast<std::int16_t>(rng()));
    break;
  case Field::UINT16:
    put(at, static_cast<std::uint16_t>(rng()));
    break;
  case Field::INT32:
    put(at, static_cast<std::int32_t>(rng()));
    break;
  case Field::UINT32:
    put(at, static_cast<std::uint32_t>(rng()));
    break;
#if PCL_VERSION_COMPARE(>=, 1, 13, 0)
  case Field::INT64:
    put(at, static_cast<std::int64_t>(rng()));
    break;
  case Field::UINT64:
    put(at, static_cast<std::uint64_t>(rng()));
    break;
#endif
  default:
    FAIL() << "no such datatype " << int(datatype);
  }
}

/** A cloud of the given fields, packed unless gaps are asked for, with float values of
 *  varied magnitudes (a georeferenced offset for z, unit and tiny values), random integers,
 *  and, every nan_every points, NaN x, y, z in the float fields. */
pcl::PCLPointCloud2
makeBlob(const std::vector<FieldSpec>& specs, std::uint32_t width, std::uint32_t height,
         std::uint64_t seed, int nan_every = 0)
{
  pcl::PCLPointCloud2 blob;
  blob.width = width;
  blob.height = height;
  std::uint32_t offset = 0;
  for (const FieldSpec& spec : specs) {
    if (spec.name == kGap) {
      offset += spec.count;
      continue;
    }
    Field field;
    field.name = spec.name;
    field.offset = offset;
    field.datatype = spec.datatype;
    field.count = spec.count;
    blob.fields.push_back(field);
    offset += static_cast<std::uint32_t>(pcl::getFieldSize(spec.datatype)) * spec.count;
  }
  blob.point_step = offset;
  blob.row_step = offset * width;
  blob.is_dense = nan_every == 0;
  blob.data.resize(static_cast<std::size_t>(blob.row_step) * height);
  std::mt19937_64 rng(seed);
  const double scales[] = {1.0, 1e-6, 3.7e5, 1e-30, 12345.678};
  for (std::size_t i = 0; i < static_cast<std::size_t>(width) * height; ++i) {
    const bool nan_point = nan_every > 0 && i % static_cast<std::size_t>(nan_every) == 3;
    for (const Field& field : blob.fields) {
      const bool coordinate = field.name == "x" || field.name == "y" || field.name == "z";
      const std::size_t size = pcl::getFieldSize(field.datatype);
      for (std::uint32_t e = 0; e < field.count; ++e) {
        double value = scales[(i + e) % 5] * io_test::uniform(rng);
        if (coordinate && field.name == "z" && i % 2 == 0)
          value += 4.0e6;
        if (coordinate && nan_point)
          value = std::numeric_limits<double>::quiet_NaN();
        putValue(blob.data.data() + i * blob.point_step + field.offset + e * size, field.datatype,
                 value, rng);
      }
    }
  }
  return blob;
}

void
pclWrite(const std::string& path, const pcl::PCLPointCloud2& blob, Encoding encoding)
{
  pcl::PCDWriter writer;
  int result = -1;
  if (encoding == Encoding::Ascii)
    result = writer.writeASCII(path, blob); // PCL's default precision (8 digits)
  else if (encoding == Encoding::Binary)
    result = writer.writeBinary(path, blob);
  else
    result = writer.writeBinaryCompressed(path, blob);
  ASSERT_EQ(result, 0) << path;
}

/** The first element of a field of PCL's decoded blob as a float: the bits of a float
 *  field, the value of others rounded to float (through double, as the library converts). */
std::uint32_t
referenceBits(const pcl::PCLPointCloud2& blob, std::size_t point, const std::string& name)
{
  const int index = pcl::getFieldIndex(blob, name);
  EXPECT_GE(index, 0) << name;
  const Field& field = blob.fields[static_cast<std::size_t>(index)];
  const std::uint8_t* at = blob.data.data() + point * blob.point_step + field.offset;
  float value = 0.0f;
  switch (field.datatype) {
#define PCL_L1SKELETON_TEST_AS(TYPE)                                                       \
  {                                                                                        \
    TYPE typed;                                                                            \
    std::memcpy(&typed, at, sizeof(TYPE));                                                 \
    value = static_cast<float>(static_cast<double>(typed));                               \
    break;                                                                                 \
  }
  case Field::FLOAT32:
    std::memcpy(&value, at, sizeof(float));
    break;
  case Field::FLOAT64:
    PCL_L1SKELETON_TEST_AS(double)
  case Field::INT8:
    PCL_L1SKELETON_TEST_AS(std::int8_t)
  case Field::UINT8:
    PCL_L1SKELETON_TEST_AS(std::uint8_t)
  case Field::INT16:
    PCL_L1SKELETON_TEST_AS(std::int16_t)
  case Field::UINT16:
    PCL_L1SKELETON_TEST_AS(std::uint16_t)
  case Field::INT32:
    PCL_L1SKELETON_TEST_AS(std::int32_t)
  case Field::UINT32:
    PCL_L1SKELETON_TEST_AS(std::uint32_t)
#if PCL_VERSION_COMPARE(>=, 1, 13, 0)
  case Field::INT64:
    PCL_L1SKELETON_TEST_AS(std::int64_t)
  case Field::UINT64:
    PCL_L1SKELETON_TEST_AS(std::uint64_t)
#endif
#undef PCL_L1SKELETON_TEST_AS
  default:
    ADD_FAILURE() << "datatype " << int(field.datatype);
  }
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

std::uint32_t
bitsOf(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

std::string
readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/** The library must read from the file the points that PCL reads from it, bit for bit,
 *  with its width and height. Returns the number of points of NaN x, so that callers can
 *  check that the NaN case was covered. */
std::size_t
expectFileSameAsPcl(const std::string& path)
{
  pcl::PCLPointCloud2 reference;
  if (pcl::io::loadPCDFile(path, reference) < 0) {
    ADD_FAILURE() << "PCL cannot read " << path;
    return 0;
  }
  Cloud ours;
  std::string error;
  if (!readPointCloud(path, ours, error)) {
    ADD_FAILURE() << error;
    return 0;
  }
  EXPECT_EQ(ours.width, reference.width);
  EXPECT_EQ(ours.height, reference.height);
  const std::size_t points = static_cast<std::size_t>(reference.width) * reference.height;
  if (ours.size() != points) {
    ADD_FAILURE() << ours.size() << " points instead of " << points;
    return 0;
  }
  std::size_t mismatches = 0, nan_points = 0;
  bool all_finite = true;
  for (std::size_t i = 0; i < points; ++i) {
    const std::array<std::uint32_t, 3> expected = {referenceBits(reference, i, "x"),
                                                   referenceBits(reference, i, "y"),
                                                   referenceBits(reference, i, "z")};
    const std::array<std::uint32_t, 3> actual = {bitsOf(ours[i].x), bitsOf(ours[i].y),
                                                 bitsOf(ours[i].z)};
    if (expected != actual && mismatches++ < 3)
      ADD_FAILURE() << "point " << i << ": " << ours[i] << " differs from PCL's";
    if (std::isnan(ours[i].x))
      ++nan_points;
    all_finite = all_finite && std::isfinite(ours[i].x) && std::isfinite(ours[i].y) &&
                 std::isfinite(ours[i].z);
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(ours.is_dense, all_finite);
  return nan_points;
}

/** PCL writes blob in each encoding, and expectFileSameAsPcl reads each file. Returns the
 *  number of NaN points seen in all. */
std::size_t
expectSameAsPcl(const pcl::PCLPointCloud2& blob, const std::string& test)
{
  const std::string folder = io_test::freshFolder("pcd_vs_pcl_" + test);
  std::size_t nan_points = 0;
  for (const Encoding encoding : {Encoding::Ascii, Encoding::Binary, Encoding::Compressed}) {
    SCOPED_TRACE(nameOf(encoding));
    const std::string path = folder + "/" + nameOf(encoding) + ".pcd";
    pclWrite(path, blob, encoding);
    EXPECT_NE(readAll(path).find(std::string("\nDATA ") + nameOf(encoding) + "\n"),
              std::string::npos);
    nan_points += expectFileSameAsPcl(path);
  }
  return nan_points;
}
} // namespace

TEST(PcdAgainstPcl, FloatCoordinatesAmongOtherFields)
{
  // Fields before, between and after x y z, of other types and counts; organized, with NaN.
  const pcl::PCLPointCloud2 blob = makeBlob({{"intensity", Field::FLOAT32, 1},
                                             {"x", Field::FLOAT32, 1},
                                             {"ring", Field::UINT16, 1},
                                             {"y", Field::FLOAT32, 1},
                                             {"z", Field::FLOAT32, 1},
                                             {"normal", Field::FLOAT32, 3},
                                             {"label", Field::UINT8, 1},
                                             {"t", Field::FLOAT64, 1}},
                                            23, 11, 1, 7);
  EXPECT_GT(expectSameAsPcl(blob, "float"), 0u);

  // PCL's own conversion agrees with the reference this test computes from its blob.
  const std::string folder = io_test::freshFolder("pcd_vs_pcl_float_conversion");
  pclWrite(folder + "/b.pcd", blob, Encoding::Binary);
  pcl::PCLPointCloud2 reference;
  ASSERT_EQ(pcl::io::loadPCDFile(folder + "/b.pcd", reference), 0);
  Cloud converted;
  pcl::fromPCLPointCloud2(reference, converted);
  Cloud ours;
  std::string error;
  ASSERT_TRUE(readPointCloud(folder + "/b.pcd", ours, error)) << error;
  ASSERT_EQ(ours.size(), converted.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_EQ(bitsOf(ours[i].x), bitsOf(converted[i].x)) << i;
    EXPECT_EQ(bitsOf(ours[i].y), bitsOf(converted[i].y)) << i;
    EXPECT_EQ(bitsOf(ours[i].z), bitsOf(converted[i].z)) << i;
  }
}

TEST(PcdAgainstPcl, PaddedLayouts)
{
  // Bytes between and after the fields (as in PCL's own point types): PCL's binary writer
  // names them "_" fields, its compressed writer leaves them out, its ascii writer too.
  const pcl::PCLPointCloud2 blob = makeBlob({{"x", Field::FLOAT32, 1},
                                             {"y", Field::FLOAT32, 1},
                                             {"z", Field::FLOAT32, 1},
                                             {kGap, Field::UINT8, 4},
                                             {"rgba", Field::UINT32, 1},
                                             {kGap, Field::UINT8, 12},
                                             {"curvature", Field::FLOAT32, 1},
                                             {kGap, Field::UINT8, 3}},
                                            300, 1, 3, 13);
  EXPECT_GT(expectSameAsPcl(blob, "padded"), 0u);
  const std::string folder = io_test::freshFolder("pcd_vs_pcl_padded_layout");
  pclWrite(folder + "/b.pcd", blob, Encoding::Binary);
  const std::string written = readAll(folder + "/b.pcd");
  const std::size_t fields = written.find("\nFIELDS ");
  EXPECT_EQ(written.substr(fields, written.find('\n', fields + 1) - fields),
            "\nFIELDS x y z _ rgba _ curvature _")
      << "PCL no longer writes padding fields: this test does not cover them";
}

TEST(PcdAgainstPcl, PaddingFieldsInFilesOfOtherWriters)
{
  // "_" fields where PCL's writers write none: in ascii data (PCL counts their values and
  // skips them, as the library does) and in compressed data (PCL leaves them out of the
  // fields' block but then lays the points out as if they had no padding, reading other
  // values than the file holds: the library refuses the file).
  const std::size_t points = 50;
  const std::string head = "VERSION 0.7\nFIELDS _ x y _ z\nSIZE 1 4 4 2 4\nTYPE U F F U F\n"
                           "COUNT 2 1 1 3 1\nWIDTH 10\nHEIGHT 5\nPOINTS 50\nDATA ";
  std::mt19937_64 rng(14);
  std::vector<std::array<float, 3>> xyz(points);
  for (auto& point : xyz)
    for (float& value : point)
      value = static_cast<float>(io_test::uniform(rng) * 1000.0);
  std::string ascii = head + "ascii\n";
  std::string binary = head + "binary\n";
  std::vector<std::uint8_t> block; // x of every point, then y, then z, then the rest
  for (int k = 0; k < 3; ++k)
    for (const auto& point : xyz) {
      std::uint8_t raw[4];
      std::memcpy(raw, &point[static_cast<std::size_t>(k)], 4);
      block.insert(block.end(), raw, raw + 4);
    }
  block.resize(points * 20, 0x5a); // the point size is 2 + 4 + 4 + 6 + 4
  for (const auto& point : xyz) {
    std::ostringstream line;
    line.precision(9);
    line << "1 2 " << point[0] << " " << point[1] << " 3 4 5 " << point[2] << "\n";
    ascii += line.str();
    binary.append("\x01\x02", 2);
    binary.append(reinterpret_cast<const char*>(&point[0]), 8);
    binary.append("\x03\x04\x05\x06\x07\x08", 6);
    binary.append(reinterpret_cast<const char*>(&point[2]), 4);
  }
  std::vector<std::uint8_t> compressed(block.size() * 2 + 64);
  const unsigned int size =
      pcl::lzfCompress(block.data(), static_cast<unsigned int>(block.size()), compressed.data(),
                       static_cast<unsigned int>(compressed.size()));
  ASSERT_GT(size, 0u);
  std::string packed = head + "binary_compressed\n";
  const std::uint32_t sizes[2] = {size, static_cast<std::uint32_t>(block.size())};
  packed.append(reinterpret_cast<const char*>(sizes), 8);
  packed.append(reinterpret_cast<const char*>(compressed.data()), size);

  const std::string folder = io_test::freshFolder("pcd_vs_pcl_hand_made_padding");
  const std::pair<const char*, std::string*> files[] = {
      {"ascii", &ascii}, {"binary", &binary}, {"binary_compressed", &packed}};
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    const std::string path = folder + "/" + name + ".pcd";
    io_test::writeBytes(path, *bytes);
    Cloud cloud;
    std::string error;
    if (bytes == &packed) {
      pcl::PCLPointCloud2 theirs;
      ASSERT_EQ(pcl::io::loadPCDFile(path, theirs), 0);
      float y17 = 0.0f;
      std::memcpy(&y17, theirs.data.data() + 17 * theirs.point_step + 6, 4);
      EXPECT_NE(bitsOf(y17), bitsOf(xyz[17][1])) << "PCL reads such files right now";
      EXPECT_FALSE(readPointCloud(path, cloud, error));
      EXPECT_NE(error.find("padding field ('_') in binary_compressed"), std::string::npos)
          << error;
      continue;
    }
    expectFileSameAsPcl(path);
    ASSERT_TRUE(readPointCloud(path, cloud, error)) << error;
    EXPECT_EQ(cloud[17].y, xyz[17][1]); // PCL and the library are right, not only alike
    EXPECT_EQ(cloud[49].z, xyz[49][2]);
  }
}

TEST(PcdAgainstPcl, DoubleCoordinates)
{
  const pcl::PCLPointCloud2 blob = makeBlob({{"time", Field::FLOAT64, 1},
                                             {"x", Field::FLOAT64, 1},
                                             {"y", Field::FLOAT64, 1},
                                             {"z", Field::FLOAT64, 1},
                                             {"id", Field::INT32, 1}},
                                            300, 1, 2, 11);
  EXPECT_GT(expectSameAsPcl(blob, "double"), 0u);
}

TEST(PcdAgainstPcl, IntegerAndMixedCoordinates)
{
  expectSameAsPcl(makeBlob({{"x", Field::INT32, 1},
                            {"y", Field::UINT16, 1},
                            {"w", Field::FLOAT32, 2},
                            {"z", Field::INT8, 1}},
                           40, 5, 4),
                  "integer");
  expectSameAsPcl(makeBlob({{"z", Field::UINT32, 1},
                            {"x", Field::FLOAT64, 1},
                            {"y", Field::INT16, 1},
                            {"u", Field::UINT8, 1}},
                           200, 1, 5),
                  "mixed");
#if PCL_VERSION_COMPARE(>=, 1, 13, 0)
  expectSameAsPcl(makeBlob({{"x", Field::INT64, 1},
                            {"y", Field::UINT64, 1},
                            {"z", Field::FLOAT32, 1}},
                           100, 1, 6),
                  "integer64");
#endif
}

TEST(PcdAgainstPcl, FieldsOfSeveralElementsGiveTheirFirst)
{
  // PCL decodes the data; of x and z, which have two elements, the library takes the first.
  // (pcl::fromPCLPointCloud2 would match no x and leave it at 0.)
  EXPECT_GT(expectSameAsPcl(makeBlob({{"x", Field::FLOAT32, 2},
                                      {"y", Field::FLOAT32, 1},
                                      {"z", Field::FLOAT64, 2}},
                                     60, 2, 8, 5),
                            "counts"),
            0u);
}

TEST(PcdWriter, SameBytesAsPcl)
{
  const std::string folder = io_test::freshFolder("pcd_writer_vs_pcl");
  std::vector<Cloud> clouds;
  clouds.push_back(io_test::randomCloud(1000, 31));
  clouds.push_back(io_test::randomCloud(1, 32));
  Cloud organized = io_test::randomCloud(200, 33);
  organized.width = 20;
  organized.height = 10;
  organized[7].x = organized[7].y = organized[7].z = std::numeric_limits<float>::quiet_NaN();
  organized[8].y = -std::numeric_limits<float>::infinity();
  organized.is_dense = false;
  clouds.push_back(organized);
  // A viewpoint of its own: PCL writes it with 6 significant digits.
  Cloud placed = io_test::randomCloud(50, 34);
  placed.sensor_origin_ = Eigen::Vector4f(1.5f, -2.0f, 3.1234567e6f, 0.0f);
  placed.sensor_orientation_ = Eigen::Quaternionf(0.70710678f, 0.0f, 0.70710678f, 1e-7f);
  clouds.push_back(placed);
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    SCOPED_TRACE(c);
    const std::string ours_path = folder + "/ours" + std::to_string(c) + ".pcd";
    const std::string pcl_path = folder + "/pcl" + std::to_string(c) + ".pcd";
    std::string error;
    ASSERT_TRUE(pcl::l1skeleton::io::writePointCloud(ours_path, clouds[c], error)) << error;
    ASSERT_EQ(pcl::io::savePCDFileBinary(pcl_path, clouds[c]), 0);
    const std::string ours = readAll(ours_path);
    const std::string theirs = readAll(pcl_path);
    EXPECT_EQ(ours.size(), theirs.size());
    EXPECT_TRUE(ours == theirs) << ours.substr(0, 300) << "\n---\n" << theirs.substr(0, 300);
    // The stream overload writes the same bytes.
    std::ostringstream stream;
    ASSERT_TRUE(pcl::l1skeleton::io::writePcdCloud(stream, clouds[c], error)) << error;
    EXPECT_TRUE(stream.str() == theirs);
    // And PCL reads ours back as it was.
    Cloud back;
    ASSERT_EQ(pcl::io::loadPCDFile(ours_path, back), 0);
    ASSERT_EQ(back.size(), clouds[c].size());
    EXPECT_EQ(back.width, clouds[c].width);
    EXPECT_EQ(back.height, clouds[c].height);
    for (std::size_t i = 0; i < back.size(); ++i)
      EXPECT_EQ(bitsOf(back[i].y), bitsOf(clouds[c][i].y)) << i;
  }
}

TEST(PcdReader, TruncatedDataIsRefusedInEveryEncoding)
{
  const pcl::PCLPointCloud2 blob = makeBlob(
      {{"x", Field::FLOAT32, 1},
       {"y", Field::FLOAT32, 1},
       {"z", Field::FLOAT32, 1},
       {"i", Field::UINT8, 1}},
      500, 1, 9);
  const std::string folder = io_test::freshFolder("pcd_truncated");
  for (const Encoding encoding : {Encoding::Ascii, Encoding::Binary, Encoding::Compressed}) {
    SCOPED_TRACE(nameOf(encoding));
    const std::string path = folder + "/" + nameOf(encoding) + ".pcd";
    pclWrite(path, blob, encoding);
    const std::string whole = readAll(path);
    Cloud cloud;
    std::string error;
    ASSERT_TRUE(readPointCloudFromBuffer(whole, ".pcd", cloud, error)) << error;
    const std::size_t data = whole.find("\nDATA ");
    const std::size_t start = whole.find('\n', data + 1) + 1;
    // PCL's binary writers pad their files to whole pages: the data ends before the file.
    std::size_t end = start + 500 * 13;
    if (encoding == Encoding::Compressed) {
      std::uint32_t compressed = 0;
      std::memcpy(&compressed, &whole[start], 4);
      end = start + 8 + compressed;
    }
    ASSERT_LE(end, whole.size());
    std::vector<std::size_t> cuts = {start, start + 1, start + 7, start + 8, start + 9,
                                     (start + end) / 2, end - 1};
    if (encoding == Encoding::Ascii) {
      // Within the last value the text stays a number, so cut before it (and before the
      // last line): a line then lacks a value, or a point is missing.
      const std::size_t last_blank = whole.find_last_of(' ');
      cuts = {start, (start + whole.size()) / 2, last_blank, whole.rfind('\n', whole.size() - 2)};
    }
    for (const std::size_t cut : cuts) {
      cloud.push_back(pcl::PointXYZ(1, 2, 3));
      EXPECT_FALSE(readPointCloudFromBuffer(whole.substr(0, cut), ".pcd", cloud, error))
          << "cut at " << cut << " of " << whole.size();
      EXPECT_TRUE(cloud.empty());
      EXPECT_FALSE(error.empty());
    }
  }
}

TEST(PcdReader, CorruptCompressedDataIsRefusedOrReadWithinBounds)
{
  const pcl::PCLPointCloud2 blob = makeBlob(
      {{"x", Field::FLOAT32, 1}, {"y", Field::FLOAT32, 1}, {"z", Field::FLOAT32, 1}}, 400, 1, 10);
  const std::string folder = io_test::freshFolder("pcd_corrupt_compressed");
  pclWrite(folder + "/c.pcd", blob, Encoding::Compressed);
  const std::string whole = readAll(folder + "/c.pcd");
  const std::size_t start = whole.find('\n', whole.find("\nDATA ") + 1) + 1;
  // A wrong uncompressed size, a compressed size past the end of the file.
  std::string wrong = whole;
  wrong[start + 4] = static_cast<char>(wrong[start + 4] + 1);
  Cloud cloud;
  std::string error;
  EXPECT_FALSE(readPointCloudFromBuffer(wrong, ".pcd", cloud, error));
  wrong = whole;
  const auto past_the_end = static_cast<std::uint32_t>(whole.size() - start - 7);
  std::memcpy(&wrong[start], &past_the_end, 4);
  EXPECT_FALSE(readPointCloudFromBuffer(wrong, ".pcd", cloud, error));
  EXPECT_NE(error.find("present"), std::string::npos) << error;
  // A compressed size one byte short: the last run is cut.
  wrong = whole;
  std::uint32_t compressed = 0;
  std::memcpy(&compressed, &wrong[start], 4);
  --compressed;
  std::memcpy(&wrong[start], &compressed, 4);
  EXPECT_FALSE(readPointCloudFromBuffer(wrong, ".pcd", cloud, error));
  EXPECT_NE(error.find("not LZF data"), std::string::npos) << error;
  // Random bytes of the stream changed: LZF has no checksum, so the reader may read other
  // points, but never out of bounds (the sanitizer build checks), and says why it refuses.
  std::mt19937_64 rng(12);
  int refused = 0;
  for (int round = 0; round < 300; ++round) {
    std::string mutated = whole;
    for (int e = 0; e < 1 + round % 3; ++e)
      mutated[start + 8 + rng() % (whole.size() - start - 8)] = static_cast<char>(rng());
    cloud.clear();
    if (readPointCloudFromBuffer(mutated, ".pcd", cloud, error))
      EXPECT_EQ(cloud.size(), 400u);
    else {
      EXPECT_FALSE(error.empty());
      EXPECT_TRUE(cloud.empty());
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
}

TEST(PcdReader, AsciiValuesAreCheckedLineByLine)
{
  const std::string head = "VERSION 0.7\nFIELDS x y z i\nSIZE 4 8 2 1\nTYPE F F I U\n"
                           "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n";
  Cloud cloud;
  std::string error;
  // NaN in any case, inf, signs, CR line ends, a blank line, tabs; lines after the last point
  // are not read (as in PCL).
  ASSERT_TRUE(readPointCloudFromBuffer(head + "NaN -nan +7 1\r\n \t\r\n1e-50\t-inf\t-32768 255\n"
                                              "3.4028235e+38 3.4028234e+38 32767 0\nnot read\n",
                                       ".pcd", cloud, error))
      << error;
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_TRUE(std::isnan(cloud[0].x));
  EXPECT_TRUE(std::isnan(cloud[0].y));
  EXPECT_EQ(cloud[0].z, 7.0f);
  EXPECT_EQ(cloud[1].y, -std::numeric_limits<float>::infinity());
  EXPECT_EQ(cloud[1].z, -32768.0f);
  EXPECT_EQ(cloud[1].x, 0.0f); // below the smallest float
  EXPECT_EQ(cloud[2].x, std::numeric_limits<float>::max());
  EXPECT_EQ(cloud[2].y, std::numeric_limits<float>::max());
  EXPECT_FALSE(cloud.is_dense);

  const std::pair<std::string, std::string> refused[] = {
      // (Values of two digits: the text must be long enough for the header's points, or
      // the size check refuses it first.)
      {"10 20 30 40\n10 20 30\n10 20 30 40\n", "line 11: 3 values where the fields have 4"},
      {"10 20 30 40\n10 20 30 40 50\n10 20 30 40\n", "line 11: 5 values"},
      {"10 20 30 40\n10 20 30 40\n10 zwei 30 40\n", "line 12: bad 'y' value 'zwei'"},
      {"10 20 30 40\n1.5x 20 30 40\n10 20 30 40\n", "line 11: bad 'x' value '1.5x'"},
      {"10 20 30 40\n10 20 32768 40\n10 20 30 40\n", "bad 'z' value '32768' for TYPE I of SIZE 2"},
      {"10 20 30 40\n10 20 1.5 40\n10 20 30 40\n", "bad 'z' value '1.5'"},
      {"10 20 30 40\n1e39 20 30 40\n10 20 30 40\n", "bad 'x' value '1e39'"},
      {"10 20 30 40\n10 1e309 30 40\n10 20 30 40\n", "bad 'y' value"},
      {"10 20 30 40\n10 20 30 40\n", "the ascii data has 2"},
      {"10 20 30 40\n# comment\n10 20 30 40\n10 20 30 40\n", "line 11: 2 values"},
  };
  for (const auto& [data, reason] : refused) {
    cloud.push_back(pcl::PointXYZ(1, 2, 3));
    EXPECT_FALSE(readPointCloudFromBuffer(head + data, ".pcd", cloud, error)) << data;
    EXPECT_NE(error.find(reason), std::string::npos) << "expected '" << reason << "' in: " << error;
    EXPECT_TRUE(cloud.empty());
  }
  // The value of a field that is not a coordinate is not read (only counted).
  EXPECT_TRUE(readPointCloudFromBuffer(head + "1 2 3 x\n1 2 3 300\n1 2 3 -1\n", ".pcd", cloud,
                                       error))
      << error;
}
