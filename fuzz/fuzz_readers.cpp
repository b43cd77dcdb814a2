/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * libFuzzer target: arbitrary bytes -> pcl::l1skeleton::io::readPointCloudFromBuffer.
 * The reader must never crash, hang or allocate without bound; it returns true with a
 * non-empty cloud whose width x height is its size, or false with an empty cloud and a
 * message.
 *
 * Input layout: the first byte picks the format, ('0' + k) selecting the k-th of pcd, ply,
 * xyz, txt, csv (any byte works, modulo 5); the rest is the content of the file, PCD
 * included (the library decodes PCD itself, LZF-compressed data too, in memory).
 */
#include <pcl_l1skeleton/io/cloud_io.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
[[noreturn]] void
fail(const char* what, const std::string& extension, const std::string& error)
{
  std::fprintf(stderr, "fuzz_readers (%s): contract broken: %s ('%s')\n", extension.c_str(), what,
               error.c_str());
  std::abort();
}
} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
    return 0;
  static const char* const kExtensions[5] = {"pcd", "ply", "xyz", "txt", "csv"};
  const std::string extension = kExtensions[(data[0] + 2u) % 5u]; // '0' is 48: 48 + 2 = 0 mod 5
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);

  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back(pcl::PointXYZ(1.0f, 2.0f, 3.0f)); // must be cleared whatever happens
  std::string error;
  const bool ok = pcl::l1skeleton::io::readPointCloudFromBuffer(bytes, extension, cloud, error);
  if (ok) {
    if (cloud.empty())
      fail("success with an empty cloud", extension, error);
    if (static_cast<std::size_t>(cloud.width) * cloud.height != cloud.size())
      fail("width x height differs from the number of points", extension, error);
  }
  else {
    if (!cloud.empty())
      fail("failure left points in the cloud", extension, error);
    if (error.empty())
      fail("failure without a message", extension, error);
  }
  return 0;
}
