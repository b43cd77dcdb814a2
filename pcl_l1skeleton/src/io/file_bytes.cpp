/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/file_bytes.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace fs = std::filesystem;

namespace pcl
{
namespace l1skeleton
{
namespace io
{
bool
checkRegularFile(const std::string& path, std::string& error)
{
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) {
    error = path + ": file not found";
    return false;
  }
  if (fs::is_directory(status)) {
    error = path + ": is a folder, not a file";
    return false;
  }
  if (!fs::is_regular_file(status)) {
    error = path + ": not a regular file";
    return false;
  }
  return true;
}

bool
readFileBytes(const std::string& path, std::string& bytes, std::string& error)
{
  bytes.clear();
  if (!checkRegularFile(path, error))
    return false;
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) {
    error = path + ": cannot get the file size: " + ec.message();
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open for reading: " + std::strerror(errno);
    return false;
  }
  bytes.assign(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(&bytes[0], static_cast<std::streamsize>(size))) {
    error = path + ": cannot read the file";
    bytes.clear();
    return false;
  }
  return true;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
