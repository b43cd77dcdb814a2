/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * The PLY reader on hand-made files in the three encodings, with extra properties, list
 * properties and extra elements, and on truncated, malformed and mutated files.
 */
#include "io/io_test_utils.h"

#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/ply_reader.h>

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

using pcl::l1skeleton::io::readPointCloud;
using pcl::l1skeleton::io::readPointCloudFromBuffer;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
enum class Encoding
{
  Ascii,
  LittleEndian,
  BigEndian
};

const char*
formatName(Encoding encoding)
{
  switch (encoding) {
  case Encoding::Ascii:
    return "ascii";
  case Encoding::LittleEndian:
    return "binary_little_endian";
  default:
    return "binary_big_endian";
  }
}

/** Writes PLY data values by type name, independently of the reader: the bytes of each
 *  binary value are produced by shifting its bit pattern in the wanted order. */
class PlyData
{
public:
  explicit PlyData(Encoding encoding) : encoding_(encoding) {}

  PlyData&
  put(const std::string& type, double value)
  {
    if (encoding_ == Encoding::Ascii) {
      if (!text_.empty() && text_.back() != '\n')
        text_ += ' ';
      std::ostringstream number;
      number.precision(17);
      number << value;
      text_ += number.str();
      return *this;
    }
    std::uint64_t bits = 0;
    std::size_t size = 0;
    if (type == "char" || type == "int8")
      bits = static_cast<std::uint8_t>(static_cast<std::int8_t>(value)), size = 1;
    else if (type == "uchar" || type == "uint8")
      bits = static_cast<std::uint8_t>(value), size = 1;
    else if (type == "short" || type == "int16")
      bits = static_cast<std::uint16_t>(static_cast<std::int16_t>(value)), size = 2;
    else if (type == "ushort" || type == "uint16")
      bits = static_cast<std::uint16_t>(value), size = 2;
    else if (type == "int" || type == "int32")
      bits = static_cast<std::uint32_t>(static_cast<std::int32_t>(value)), size = 4;
    else if (type == "uint" || type == "uint32")
      bits = static_cast<std::uint32_t>(value), size = 4;
    else if (type == "float" || type == "float32") {
      const float f = static_cast<float>(value);
      std::uint32_t word;
      std::memcpy(&word, &f, 4);
      bits = word, size = 4;
    }
    else {
      std::memcpy(&bits, &value, 8);
      size = 8;
    }
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t shift = 8 * (encoding_ == Encoding::BigEndian ? size - 1 - i : i);
      text_ += static_cast<char>((bits >> shift) & 0xffu);
    }
    return *this;
  }

  /** Ends a row (a line in ascii; nothing in binary). */
  PlyData&
  row()
  {
    if (encoding_ == Encoding::Ascii)
      text_ += '\n';
    return *this;
  }

  const std::string&
  bytes() const
  {
    return text_;
  }

private:
  Encoding encoding_;
  std::string text_;
};

const Encoding all_encodings[] = {Encoding::Ascii, Encoding::LittleEndian, Encoding::BigEndian};

/** The points the hand-made files hold. */
const float expected_xyz[4][3] = {
    {1.5f, -2.25f, 3.0f}, {-0.125f, 1e-3f, 12345.678f}, {4e6f, -7.0f, 0.0f}, {0.1f, 0.2f, 0.3f}};

/** Vertices like a PCL-written scan (corn.ply): rgb, normals, curvature, then a camera
 *  element and faces (a list property) after the vertices. */
std::string
scanLikeFile(Encoding encoding)
{
  std::string header = std::string("ply\nformat ") + formatName(encoding) +
                       " 1.0\ncomment PCL generated\nobj_info a test file\n"
                       "element vertex 4\nproperty float x\nproperty float y\n"
                       "property float z\nproperty uchar red\nproperty uchar green\n"
                       "property uchar blue\nproperty float nx\nproperty float ny\n"
                       "property float nz\nproperty float curvature\n"
                       "element camera 1\n";
  const char* camera_floats[] = {"view_px", "view_py", "view_pz", "x_axisx", "x_axisy",
                                 "x_axisz", "y_axisx", "y_axisy", "y_axisz", "z_axisx",
                                 "z_axisy", "z_axisz", "focal", "scalex", "scaley",
                                 "centerx", "centery"};
  for (const char* name : camera_floats)
    header += std::string("property float ") + name + "\n";
  header += "property int viewportx\nproperty int viewporty\nproperty float k1\n"
            "property float k2\nelement face 2\nproperty list uchar int vertex_indices\n"
            "end_header\n";
  PlyData data(encoding);
  for (int i = 0; i < 4; ++i) {
    data.put("float", expected_xyz[i][0]).put("float", expected_xyz[i][1]);
    data.put("float", expected_xyz[i][2]);
    data.put("uchar", 255).put("uchar", 10 * i).put("uchar", 0);
    data.put("float", 0.0).put("float", 0.6).put("float", -0.8).put("float", 0.01 * i);
    data.row();
  }
  for (int k = 0; k < 17; ++k)
    data.put("float", 0.5 * k);
  data.put("int", 640).put("int", 480).put("float", 0.0).put("float", 0.0).row();
  data.put("uchar", 3).put("int", 0).put("int", 1).put("int", 2).row();
  data.put("uchar", 0).row(); // an empty list
  return header + data.bytes();
}

/** Faces (a list property) before the vertices, vertices with mixed types and a list of
 *  their own, and edges after them. Every PLY type name is used at least once. */
std::string
meshLikeFile(Encoding encoding)
{
  const std::string header =
      std::string("ply\r\nformat ") + formatName(encoding) +
      " 1.0\r\ncomment faces first\r\n"
      "element face 2\r\nproperty list uchar int vertex_indices\r\nproperty short flags\r\n"
      "element vertex 4\r\nproperty char a\r\nproperty double x\r\nproperty int8 b\r\n"
      "property float32 y\r\nproperty list ushort float weights\r\nproperty float64 z\r\n"
      "property uint16 c\r\nproperty int16 d\r\nproperty uint8 e\r\nproperty int32 f\r\n"
      "property uint32 g\r\nproperty uint h\r\n"
      "element edge 1\r\nproperty list int uint vertices\r\nproperty int vertex1\r\n"
      "end_header\r\n";
  PlyData data(encoding);
  // face 0: 3 indices; face 1: 4 indices
  data.put("uchar", 3).put("int", 0).put("int", 1).put("int", 2).put("short", -3).row();
  data.put("uchar", 4).put("int", 0).put("int", 1).put("int", 2).put("int", 3);
  data.put("short", 7).row();
  for (int i = 0; i < 4; ++i) {
    data.put("char", -100).put("double", expected_xyz[i][0]).put("int8", 5);
    data.put("float32", expected_xyz[i][1]);
    data.put("ushort", i); // i weights
    for (int w = 0; w < i; ++w)
      data.put("float", 0.25 * w);
    data.put("float64", expected_xyz[i][2]).put("uint16", 65535).put("int16", -32768);
    data.put("uint8", 200).put("int32", -5).put("uint32", 4000000000.0).put("uint", 1);
    data.row();
  }
  data.put("int", 2).put("uint", 0).put("uint", 3).put("int", 9).row();
  return header + data.bytes();
}

void
expectHandMadePoints(const Cloud& cloud)
{
  ASSERT_EQ(cloud.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(cloud[i].x, expected_xyz[i][0]) << i;
    EXPECT_EQ(cloud[i].y, expected_xyz[i][1]) << i;
    EXPECT_EQ(cloud[i].z, expected_xyz[i][2]) << i;
  }
}

/** x, y, z of a minimal file with one vertex element of the given property types. */
std::string
minimalFile(Encoding encoding, const std::string& type, const double values[3])
{
  std::string header = std::string("ply\nformat ") + formatName(encoding) +
                       " 1.0\nelement vertex 1\nproperty " + type + " x\nproperty " + type +
                       " y\nproperty " + type + " z\nend_header\n";
  PlyData data(encoding);
  data.put(type, values[0]).put(type, values[1]).put(type, values[2]).row();
  return header + data.bytes();
}

} // namespace

TEST(PlyReader, ScanWithColoursNormalsAndCameraElement)
{
  for (const Encoding encoding : all_encodings) {
    SCOPED_TRACE(formatName(encoding));
    Cloud cloud;
    std::string error;
    ASSERT_TRUE(readPointCloudFromBuffer(scanLikeFile(encoding), ".ply", cloud, error)) << error;
    expectHandMadePoints(cloud);
    EXPECT_TRUE(cloud.is_dense);
  }
}

TEST(PlyReader, FacesBeforeVerticesListsAndEveryTypeName)
{
  for (const Encoding encoding : all_encodings) {
    SCOPED_TRACE(formatName(encoding));
    Cloud cloud;
    std::string error;
    ASSERT_TRUE(readPointCloudFromBuffer(meshLikeFile(encoding), ".ply", cloud, error)) << error;
    expectHandMadePoints(cloud);
  }
}

TEST(PlyReader, GenericTablesReadOtherElementsAndTypesExactly)
{
  using pcl::l1skeleton::io::PlyTable;
  for (const Encoding encoding : all_encodings) {
    SCOPED_TRACE(formatName(encoding));
    std::vector<PlyTable> tables;
    std::string error;
    ASSERT_TRUE(pcl::l1skeleton::io::readPly(
        meshLikeFile(encoding),
        {{"vertex", {"a", "b", "c", "d", "e", "f", "g", "h", "missing"}},
         {"face", {"flags"}},
         {"edge", {"vertex1"}},
         {"nothere", {"x"}}},
        tables, error))
        << error;
    ASSERT_EQ(tables.size(), 4u);
    const double expected[] = {-100, 5, 65535, -32768, 200, -5, 4000000000.0, 1};
    for (std::size_t k = 0; k < 8; ++k) {
      ASSERT_TRUE(tables[0].has_property[k]);
      ASSERT_EQ(tables[0].columns[k].size(), 4u);
      EXPECT_EQ(tables[0].columns[k][3], expected[k]) << k;
    }
    EXPECT_FALSE(tables[0].has_property[8]);
    EXPECT_TRUE(tables[0].columns[8].empty());
    EXPECT_EQ(tables[1].columns[0], (std::vector<double>{-3, 7}));
    EXPECT_EQ(tables[2].columns[0], (std::vector<double>{9}));
    EXPECT_FALSE(tables[3].found);
  }
}

TEST(PlyReader, AnyScalarTypeForCoordinates)
{
  const double values[3] = {-7, 100, 3};
  for (const char* type : {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                           "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32",
                           "float64"}) {
    for (const Encoding encoding : all_encodings) {
      SCOPED_TRACE(std::string(type) + " " + formatName(encoding));
      const bool is_unsigned = type[0] == 'u';
      const double typed[3] = {is_unsigned ? 7.0 : values[0], values[1], values[2]};
      Cloud cloud;
      std::string error;
      ASSERT_TRUE(
          readPointCloudFromBuffer(minimalFile(encoding, type, typed), ".ply", cloud, error))
          << error;
      ASSERT_EQ(cloud.size(), 1u);
      EXPECT_EQ(cloud[0].x, static_cast<float>(typed[0]));
      EXPECT_EQ(cloud[0].y, 100.0f);
      EXPECT_EQ(cloud[0].z, 3.0f);
    }
  }
}

TEST(PlyReader, FromFileAsWellAsFromBuffer)
{
  const std::string folder = io_test::freshFolder("ply_file");
  const std::string path = folder + "/mesh.ply";
  io_test::writeBytes(path, meshLikeFile(Encoding::BigEndian));
  Cloud cloud;
  std::string error;
  ASSERT_TRUE(readPointCloud(path, cloud, error)) << error;
  expectHandMadePoints(cloud);
}

TEST(PlyReader, EveryTruncationOfBinaryDataIsRefused)
{
  for (const Encoding encoding : {Encoding::LittleEndian, Encoding::BigEndian}) {
    for (const std::string& file : {scanLikeFile(encoding), meshLikeFile(encoding)}) {
      pcl::l1skeleton::io::PlyHeader header;
      std::string error;
      ASSERT_TRUE(pcl::l1skeleton::io::parsePlyHeader(file, header, error)) << error;
      for (std::size_t size = 0; size < file.size(); ++size) {
        Cloud cloud;
        EXPECT_FALSE(readPointCloudFromBuffer(file.substr(0, size), ".ply", cloud, error))
            << "cut at " << size << " of " << file.size();
        EXPECT_FALSE(error.empty());
        EXPECT_TRUE(cloud.empty());
      }
    }
  }
}

TEST(PlyReader, TruncatedAsciiDataIsRefused)
{
  const std::string file = meshLikeFile(Encoding::Ascii);
  // Drop the last token (the edge's vertex1): the file ends inside the last row.
  const std::string cut = file.substr(0, file.find_last_of(' '));
  Cloud cloud;
  std::string error;
  EXPECT_FALSE(readPointCloudFromBuffer(cut, ".ply", cloud, error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  const std::string scan = scanLikeFile(Encoding::Ascii);
  EXPECT_FALSE(readPointCloudFromBuffer(scan.substr(0, scan.size() / 2), ".ply", cloud, error));
}

TEST(PlyReader, HugeCountsAreRefusedBeforeAllocating)
{
  for (const Encoding encoding : all_encodings) {
    const std::string file = std::string("ply\nformat ") + formatName(encoding) +
                             " 1.0\nelement vertex 18446744073709551615\nproperty float x\n"
                             "property float y\nproperty float z\nend_header\n1 2 3\n";
    Cloud cloud;
    std::string error;
    EXPECT_FALSE(readPointCloudFromBuffer(file, ".ply", cloud, error));
    EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  }
  // A list claiming more items than there are bytes.
  PlyData data(Encoding::LittleEndian);
  data.put("uint", 4000000000.0).put("float", 1);
  const std::string list_file =
      "ply\nformat binary_little_endian 1.0\nelement face 1\n"
      "property list uint float vertex_indices\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n" +
      data.bytes();
  Cloud cloud;
  std::string error;
  EXPECT_FALSE(readPointCloudFromBuffer(list_file, ".ply", cloud, error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  // An element without property and an absurd count holds no byte: nothing to read.
  const std::string empty_rows =
      "ply\nformat binary_little_endian 1.0\nelement nothing 18446744073709551615\n"
      "element vertex 1\nproperty uchar x\nproperty uchar y\nproperty uchar z\nend_header\n"
      "\x01\x02\x03";
  ASSERT_TRUE(readPointCloudFromBuffer(empty_rows, ".ply", cloud, error)) << error;
  EXPECT_EQ(cloud[0].z, 3.0f);
}

TEST(PlyReader, MalformedHeadersAreRefused)
{
  const std::string good_tail = "property float x\nproperty float y\nproperty float z\n"
                                "end_header\n1 2 3\n";
  const std::string bad_files[] = {
      "",
      "ply",
      "plx\nformat ascii 1.0\nelement vertex 1\n" + good_tail,
      "PLY\nformat ascii 1.0\nelement vertex 1\n" + good_tail,
      "ply\nelement vertex 1\n" + good_tail,                               // no format
      "ply\nformat binary_middle_endian 1.0\nelement vertex 1\n" + good_tail,
      "ply\nformat ascii\nelement vertex 1\n" + good_tail,
      "ply\nformat ascii 1.0\nformat ascii 1.0\nelement vertex 1\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex -3\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 1e3\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 99999999999999999999999\n" + good_tail,
      "ply\nformat ascii 1.0\nproperty float w\nelement vertex 1\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 w\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int w\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar w\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n" + good_tail, // twice
      "ply\nformat ascii 1.0\nelement vertex 1\nelement vertex 1\n" + good_tail,
      "ply\nformat ascii 1.0\nelephant 3\nelement vertex 1\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\n1 2 3\n", // no end_header
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header", // end_header without its line end: no data
      // well-formed headers that do not describe a cloud
      "ply\nformat ascii 1.0\nelement point 1\n" + good_tail,
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "end_header\n1 2\n",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\n"
      "property float y\nproperty float z\nend_header\n1 1 2 3\n",
      // bad data
      "ply\nformat ascii 1.0\nelement vertex 1\n" + std::string("property float x\nproperty "
                                                                "float y\nproperty float z\n"
                                                                "end_header\n1 two 3\n"),
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nelement vertex 1\n" +
          good_tail.substr(0, good_tail.size() - 6) + "-1\n1 2 3\n",
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nelement vertex 1\n" +
          good_tail.substr(0, good_tail.size() - 6) + "1.5 7\n1 2 3\n",
      "ply\nformat ascii 1.0\nelement vertex 1\n" + std::string("property double x\nproperty "
                                                                "float y\nproperty float z\n"
                                                                "end_header\n1e300 2 3\n"),
  };
  for (const std::string& file : bad_files) {
    Cloud cloud;
    std::string error;
    EXPECT_FALSE(readPointCloudFromBuffer(file, ".ply", cloud, error)) << file;
    EXPECT_FALSE(error.empty()) << file;
    EXPECT_TRUE(cloud.empty());
  }
  // The same tail is accepted with a correct header, so the cases above fail for their own
  // reason.
  Cloud cloud;
  std::string error;
  EXPECT_TRUE(readPointCloudFromBuffer("ply\nformat ascii 1.0\nelement vertex 1\n" + good_tail,
                                       ".ply", cloud, error))
      << error;
  EXPECT_TRUE(readPointCloudFromBuffer("ply\nformat ascii 1.0\nelement face 1\nproperty list "
                                       "uchar int v\nelement vertex 1\n" +
                                           good_tail.substr(0, good_tail.size() - 6) +
                                           "2 7 8\n1 2 3\n",
                                       ".ply", cloud, error))
      << error;
}

TEST(PlyReader, MutatedFilesNeverCrash)
{
  // Random byte changes, cuts and insertions: the reader must return (true or false)
  // without crashing, hanging or allocating without bound; run under the sanitizers too.
  std::mt19937_64 rng(2024);
  std::vector<std::string> seeds;
  for (const Encoding encoding : all_encodings) {
    seeds.push_back(scanLikeFile(encoding));
    seeds.push_back(meshLikeFile(encoding));
  }
  std::size_t accepted = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string file = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !file.empty(); ++e) {
      const std::size_t at = rng() % file.size();
      switch (rng() % 4) {
      case 0:
        file[at] = static_cast<char>(rng() & 0xff);
        break;
      case 1:
        file.resize(at);
        break;
      case 2:
        file.insert(at, 1, "0123456789 \n-.e"[rng() % 15]);
        break;
      default:
        file[at] = "0123456789 \n-.e"[rng() % 15];
        break;
      }
    }
    Cloud cloud;
    std::string error;
    if (readPointCloudFromBuffer(file, ".ply", cloud, error)) {
      ++accepted;
      EXPECT_FALSE(cloud.empty());
    }
    else
      EXPECT_FALSE(error.empty());
  }
  // Some mutations (in comments or unread values) leave a valid file.
  EXPECT_GT(accepted, 0u);
}
