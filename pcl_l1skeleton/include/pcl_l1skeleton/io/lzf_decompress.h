/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <cstddef>
#include <cstdint>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
/** \brief Decompress an LZF stream (Marc Lehmann's liblzf format, which the
 *  binary_compressed PCD encoding uses) into a buffer of exactly the expected size.
 *
 *  The stream is a sequence of runs, each opened by a control byte c: c < 32 is a literal
 *  run of the c + 1 bytes that follow; otherwise c >> 5 (plus the next byte when it is 7)
 *  plus 2 bytes are copied from (c & 0x1f) * 256 + the next byte + 1 bytes back in the
 *  output, byte by byte, so that the copy may overlap what it writes.
 *
 *  Every run is checked before it is copied: nothing is read outside the input or the
 *  output written so far, and nothing is written outside the output.
 * \param[in] in the compressed bytes
 * \param[in] in_size their number
 * \param[out] out where the decompressed bytes go (out_size bytes)
 * \param[in] out_size the decompressed size the stream must have
 * \return false when the stream is malformed (a run past the end of the input or the
 *  output, a reference before the start of the output) or does not decompress to exactly
 *  out_size bytes; out may then be partly written */
bool
decompressLzf(const std::uint8_t* in, std::size_t in_size, std::uint8_t* out, std::size_t out_size);

} // namespace io
} // namespace l1skeleton
} // namespace pcl
