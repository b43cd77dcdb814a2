/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/lzf_decompress.h>

#include <cstring>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
bool
decompressLzf(const std::uint8_t* in, std::size_t in_size, std::uint8_t* out, std::size_t out_size)
{
  std::size_t ip = 0; // next byte of the input
  std::size_t op = 0; // next byte of the output
  while (ip < in_size) {
    const std::size_t control = in[ip++];
    if (control < 32) {
      const std::size_t length = control + 1;
      if (length > in_size - ip || length > out_size - op)
        return false;
      std::memcpy(out + op, in + ip, length);
      ip += length;
      op += length;
      continue;
    }
    std::size_t length = control >> 5;
    if (length == 7) {
      if (ip == in_size)
        return false;
      length += in[ip++];
    }
    length += 2;
    if (ip == in_size)
      return false;
    const std::size_t distance = ((control & 0x1f) << 8) + in[ip++] + 1;
    if (distance > op || length > out_size - op)
      return false;
    // Byte by byte: a reference closer than its length repeats the bytes it has just
    // written (distance 1 is a run of one byte), which memcpy or memmove would not.
    const std::uint8_t* from = out + op - distance;
    for (std::size_t k = 0; k < length; ++k)
      out[op + k] = from[k];
    op += length;
  }
  return op == out_size;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
