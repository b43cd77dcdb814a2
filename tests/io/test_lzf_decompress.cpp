/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * The LZF decompressor of the binary_compressed PCD reader, against PCL's own compressor
 * and decompressor (pcl/io/lzf.h), and on malformed streams.
 */
#include <pcl_l1skeleton/io/lzf_decompress.h>

#include <pcl/io/lzf.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

using pcl::l1skeleton::io::decompressLzf;
using Bytes = std::vector<std::uint8_t>;

namespace
{
Bytes
pclCompress(const Bytes& input)
{
  Bytes compressed(input.size() * 2 + 64);
  const unsigned int size =
      pcl::lzfCompress(input.data(), static_cast<unsigned int>(input.size()), compressed.data(),
                       static_cast<unsigned int>(compressed.size()));
  EXPECT_GT(size, 0u) << "PCL could not compress " << input.size() << " bytes";
  compressed.resize(size);
  return compressed;
}

/** Decompress into a buffer of exactly out_size bytes (so that AddressSanitizer sees any
 *  write past it) from a copy of exactly the stream's bytes (any read past them). */
bool
decompress(const Bytes& stream, std::size_t out_size, Bytes& out)
{
  const Bytes exact(stream);
  out.assign(out_size, 0xa5);
  return decompressLzf(exact.data(), exact.size(), out.data(), out.size());
}

/** Inputs LZF handles in all its ways: incompressible bytes (literal runs only), runs of
 *  one byte (overlapping references of distance 1), short and long repeats (references of
 *  every length class, the extra length byte included) and float data like a cloud's. */
std::vector<Bytes>
sampleInputs()
{
  std::mt19937_64 rng(42);
  std::vector<Bytes> inputs;
  for (const std::size_t size : {1u, 2u, 3u, 31u, 32u, 33u, 264u, 1000u, 70000u}) {
    Bytes random(size);
    for (std::uint8_t& b : random)
      b = static_cast<std::uint8_t>(rng());
    inputs.push_back(random);
  }
  inputs.push_back(Bytes(100000, 0x00));
  inputs.push_back(Bytes(9, 0x7f));
  Bytes pattern;
  for (int i = 0; i < 20000; ++i)
    pattern.push_back(static_cast<std::uint8_t>("abcabcabdxyz"[i % 12]));
  inputs.push_back(pattern);
  Bytes mixed;
  for (int block = 0; block < 300; ++block) {
    const std::size_t length = rng() % 300;
    if (rng() % 2 == 0 && mixed.size() > 9000) {
      const std::size_t from = mixed.size() - 1 - rng() % 9000; // within the 8 KiB window or not
      for (std::size_t k = 0; k < length; ++k)
        mixed.push_back(mixed[from + k]);
    }
    else {
      for (std::size_t k = 0; k < length; ++k)
        mixed.push_back(static_cast<std::uint8_t>(rng() % 4));
    }
  }
  inputs.push_back(mixed);
  Bytes floats;
  for (int i = 0; i < 30000; ++i) {
    const float value = 1000.0f + 0.001f * static_cast<float>(i % 977);
    std::uint8_t raw[4];
    std::memcpy(raw, &value, 4);
    floats.insert(floats.end(), raw, raw + 4);
  }
  inputs.push_back(floats);
  return inputs;
}
} // namespace

TEST(LzfDecompress, RestoresWhatPclCompressed)
{
  for (const Bytes& input : sampleInputs()) {
    SCOPED_TRACE(input.size());
    const Bytes compressed = pclCompress(input);
    Bytes out;
    ASSERT_TRUE(decompress(compressed, input.size(), out));
    EXPECT_TRUE(out == input);
    // The size is part of the contract: one byte more or less is refused.
    EXPECT_FALSE(decompress(compressed, input.size() + 1, out));
    EXPECT_FALSE(decompress(compressed, input.size() - 1, out));
  }
}

TEST(LzfDecompress, EveryTruncationIsRefused)
{
  for (const Bytes& input : sampleInputs()) {
    if (input.size() > 2000)
      continue; // every prefix of the small ones is enough
    const Bytes compressed = pclCompress(input);
    Bytes out;
    for (std::size_t length = 0; length < compressed.size(); ++length) {
      const Bytes prefix(compressed.begin(), compressed.begin() + static_cast<long>(length));
      EXPECT_FALSE(decompress(prefix, input.size(), out)) << length << " of " << compressed.size();
    }
  }
}

TEST(LzfDecompress, MalformedStreamsAreRefused)
{
  Bytes out;
  // A literal run of 6 bytes with 1 present; of 4 bytes into an output of 2.
  EXPECT_FALSE(decompress({0x05, 'a'}, 6, out));
  EXPECT_FALSE(decompress({0x03, 'a', 'b', 'c', 'd'}, 2, out));
  // A reference before the start of the output: 3 bytes from 1 back at 0, from 2 back at 1.
  EXPECT_FALSE(decompress({0x20, 0x00}, 3, out));
  EXPECT_FALSE(decompress({0x00, 'a', 0x20, 0x01}, 4, out));
  // The same, one byte closer: valid (a run of 'a', then a repeat of "ab").
  ASSERT_TRUE(decompress({0x00, 'a', 0x20, 0x00}, 4, out));
  EXPECT_EQ(out, (Bytes{'a', 'a', 'a', 'a'}));
  ASSERT_TRUE(decompress({0x01, 'a', 'b', 0x20, 0x01}, 5, out));
  EXPECT_EQ(out, (Bytes{'a', 'b', 'a', 'b', 'a'}));
  // A long reference (length byte): 7 + 10 + 2 bytes of 'q'.
  ASSERT_TRUE(decompress({0x00, 'q', 0xe0, 10, 0x00}, 20, out));
  EXPECT_EQ(out, Bytes(20, 'q'));
  // A reference whose length or distance byte is missing.
  EXPECT_FALSE(decompress({0x00, 'a', 0x20}, 4, out));
  EXPECT_FALSE(decompress({0x00, 'a', 0xe0}, 20, out));
  EXPECT_FALSE(decompress({0x00, 'a', 0xe0, 10}, 20, out));
  // A reference that would write past the output.
  EXPECT_FALSE(decompress({0x00, 'a', 0xe0, 10, 0x00}, 19, out));
  // Overlong: a valid stream followed by more runs.
  EXPECT_FALSE(decompress({0x00, 'a', 0x20, 0x00, 0x00, 'b'}, 4, out));
  // Nothing decompresses to nothing only.
  EXPECT_TRUE(decompress({}, 0, out));
  EXPECT_FALSE(decompress({}, 1, out));
}

TEST(LzfDecompress, AgreesWithPclOnRandomStreams)
{
  // Random streams, mostly malformed: ours must accept exactly those that PCL's decompressor
  // decodes to the expected size, with the same bytes, and never read or write out of
  // bounds (AddressSanitizer in the sanitizer build).
  std::mt19937_64 rng(7);
  int accepted = 0;
  for (int round = 0; round < 20000; ++round) {
    Bytes stream(1 + rng() % 40);
    for (std::uint8_t& b : stream)
      b = static_cast<std::uint8_t>(round % 2 == 0 ? rng() : rng() % 0x30); // short runs too
    std::size_t out_size = 1 + rng() % 80;
    if (round % 4 < 2) {
      // The size PCL decodes the stream to, when it decodes it at all.
      Bytes probe(4096);
      const unsigned int decoded =
          pcl::lzfDecompress(stream.data(), static_cast<unsigned int>(stream.size()),
                             probe.data(), static_cast<unsigned int>(probe.size()));
      if (decoded > 0)
        out_size = decoded;
    }
    Bytes ours;
    const bool ok = decompress(stream, out_size, ours);
    Bytes theirs(out_size);
    const unsigned int size =
        pcl::lzfDecompress(stream.data(), static_cast<unsigned int>(stream.size()), theirs.data(),
                           static_cast<unsigned int>(theirs.size()));
    ASSERT_EQ(ok, size == out_size) << "round " << round;
    if (ok) {
      EXPECT_TRUE(ours == theirs) << "round " << round;
      ++accepted;
    }
  }
  EXPECT_GT(accepted, 50); // the comparison covered valid streams as well
}
