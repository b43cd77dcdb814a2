/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/atomic_file.h>
#include <pcl_l1skeleton/io/cloud_formats.h>
#include <pcl_l1skeleton/io/cloud_io.h>
#include <pcl_l1skeleton/io/file_bytes.h>

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace
{
enum class CloudFormat
{
  Pcd,
  Ply,
  Text, //!< .xyz and .txt: space separated
  Csv,
  Unknown
};

CloudFormat
formatOf(const std::string& extension)
{
  if (extension == ".pcd")
    return CloudFormat::Pcd;
  if (extension == ".ply")
    return CloudFormat::Ply;
  if (extension == ".xyz" || extension == ".txt")
    return CloudFormat::Text;
  if (extension == ".csv")
    return CloudFormat::Csv;
  return CloudFormat::Unknown;
}

std::string
unknownExtension(const std::string& name, const std::string& extension)
{
  return name + ": unknown point cloud extension '" + extension +
         "' (expected .pcd, .ply, .xyz, .txt or .csv)";
}

bool
parseInMemory(const std::string& bytes,
              CloudFormat format,
              pcl::PointCloud<pcl::PointXYZ>& cloud,
              std::string& error)
{
  if (format == CloudFormat::Pcd)
    return readPcdBuffer(bytes, cloud, error);
  if (format == CloudFormat::Ply)
    return readPlyCloud(bytes, cloud, error);
  return readTextCloud(bytes, cloud, error);
}

} // namespace

std::string
extensionOf(const std::string& path)
{
  std::string extension = fs::path(path).extension().string();
  if (extension.size() <= 1)
    return ""; // "name." has no usable extension
  for (char& c : extension) {
    if (c >= 'A' && c <= 'Z')
      c = static_cast<char>(c - 'A' + 'a');
  }
  return extension;
}

bool
readPointCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  cloud.clear();
  const std::string extension = extensionOf(path);
  const CloudFormat format = formatOf(extension);
  if (format == CloudFormat::Unknown) {
    error = unknownExtension(path, extension);
    return false;
  }
  std::string bytes;
  if (!readFileBytes(path, bytes, error))
    return false;
  std::string format_error;
  if (!parseInMemory(bytes, format, cloud, format_error)) {
    error = path + ": " + format_error;
    cloud.clear();
    return false;
  }
  if (cloud.empty()) {
    error = path + ": the file contains no point";
    return false;
  }
  return true;
}

bool
readPointCloudFromBuffer(const std::string& bytes,
                         const std::string& extension,
                         pcl::PointCloud<pcl::PointXYZ>& cloud,
                         std::string& error)
{
  cloud.clear();
  const std::string dotted = (!extension.empty() && extension.front() == '.') ? extension
                                                                              : "." + extension;
  // One extension only: "x.ply" or "ply.gz" name no format.
  const std::string normalized = extensionOf("buffer" + dotted);
  const CloudFormat format =
      normalized.size() == dotted.size() ? formatOf(normalized) : CloudFormat::Unknown;
  if (format == CloudFormat::Unknown) {
    error = unknownExtension("<buffer>", extension);
    return false;
  }
  std::string format_error;
  const bool ok = parseInMemory(bytes, format, cloud, format_error);
  if (!ok) {
    error = "<buffer>: " + format_error;
    cloud.clear();
    return false;
  }
  if (cloud.empty()) {
    error = "<buffer>: no point";
    return false;
  }
  return true;
}

bool
writePointCloud(const std::string& path,
                const pcl::PointCloud<pcl::PointXYZ>& cloud,
                std::string& error)
{
  const std::string extension = extensionOf(path);
  const CloudFormat format = formatOf(extension);
  if (format == CloudFormat::Unknown) {
    error = unknownExtension(path, extension);
    return false;
  }
  if (cloud.empty()) {
    error = path + ": the cloud is empty, nothing to write";
    return false;
  }
  switch (format) {
  case CloudFormat::Pcd:
    return writeStreamAtomically(
        path,
        [&cloud](std::ostream& out, std::string& write_error) {
          return writePcdCloud(out, cloud, write_error);
        },
        error);
  case CloudFormat::Ply:
    return writeStreamAtomically(
        path,
        [&cloud](std::ostream& out, std::string& write_error) {
          return writePlyCloud(out, cloud, write_error);
        },
        error);
  default: {
    const bool csv = format == CloudFormat::Csv;
    return writeStreamAtomically(
        path,
        [&cloud, csv](std::ostream& out, std::string& write_error) {
          return writeTextCloud(out, cloud, csv ? ',' : ' ', csv, write_error);
        },
        error);
  }
  }
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
