/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/atomic_file.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <system_error>

#ifdef _WIN32
#include <process.h>
#define PCL_L1SKELETON_GETPID _getpid
#else
#include <unistd.h>
#define PCL_L1SKELETON_GETPID getpid
#endif

namespace fs = std::filesystem;

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace
{
/** The folder must exist and the target must not be a folder: checked up front so the
 *  message says what is wrong rather than "cannot open the temporary file". */
bool
checkTarget(const std::string& path, std::string& error)
{
  if (path.empty()) {
    error = "cannot write: the output path is empty";
    return false;
  }
  const fs::path target(path);
  if (!target.has_filename()) {
    error = path + ": the output path names a folder, not a file";
    return false;
  }
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  const fs::file_status folder_status = fs::status(folder, ec);
  if (!fs::exists(folder_status)) {
    error = path + ": cannot write, the folder '" + folder.string() + "' does not exist";
    return false;
  }
  if (!fs::is_directory(folder_status)) {
    error = path + ": cannot write, '" + folder.string() + "' is not a folder";
    return false;
  }
  if (fs::is_directory(fs::status(target, ec))) {
    error = path + ": cannot write, it is a folder";
    return false;
  }
  return true;
}

void
removeQuietly(const std::string& path)
{
  std::error_code ec;
  fs::remove(path, ec);
}

} // namespace

std::string
temporaryPathFor(const std::string& path)
{
  const fs::path target(path);
  const std::string name = "." + target.filename().string() + ".tmp." +
                           std::to_string(static_cast<long long>(PCL_L1SKELETON_GETPID()));
  return (target.parent_path() / name).string();
}

bool
writeFileAtomically(
    const std::string& path,
    const std::function<bool(const std::string& temporary_path, std::string& error)>&
        write_temporary,
    std::string& error)
{
  if (!checkTarget(path, error))
    return false;
  const std::string temporary = temporaryPathFor(path);
  std::string write_error;
  bool written = false;
  try {
    written = write_temporary(temporary, write_error);
  }
  catch (const std::exception& e) {
    write_error = e.what();
  }
  catch (...) {
    write_error = "unknown exception";
  }
  if (!written) {
    removeQuietly(temporary);
    error = path + ": cannot write: " + (write_error.empty() ? "write failed" : write_error);
    return false;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    removeQuietly(temporary);
    error = path + ": cannot replace it with '" + temporary + "': " + reason;
    return false;
  }
  return true;
}

bool
writeStreamAtomically(const std::string& path,
                      const std::function<bool(std::ostream& out, std::string& error)>& write,
                      std::string& error)
{
  return writeFileAtomically(
      path,
      [&write](const std::string& temporary, std::string& write_error) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
          write_error = "cannot open '" + temporary + "' for writing: " + std::strerror(errno);
          return false;
        }
        if (!write(out, write_error))
          return false;
        out.flush();
        out.close();
        if (out.fail()) {
          write_error = "error while writing '" + temporary + "' (disk full?)";
          return false;
        }
        return true;
      },
      error);
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
