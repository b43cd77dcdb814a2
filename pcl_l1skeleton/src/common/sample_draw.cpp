/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/sample_draw.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
std::vector<int>
drawSamples(std::size_t n, std::size_t m, std::uint64_t seed)
{
  m = std::min(m, n);
  std::vector<int> pool(n);
  std::iota(pool.begin(), pool.end(), 0);
  std::mt19937_64 rng(seed);
  // Partial Fisher-Yates; the modulo bias is below 2^-40 for any cloud that fits in memory.
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng() % (n - i));
    std::swap(pool[i], pool[j]);
  }
  pool.resize(m);
  std::sort(pool.begin(), pool.end());
  return pool;
}

} // namespace l1skeleton
} // namespace pcl
