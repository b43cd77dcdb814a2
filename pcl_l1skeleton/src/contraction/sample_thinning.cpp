/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/sample_subset.h>
#include <pcl_l1skeleton/contraction/sample_thinning.h>

namespace pcl
{
namespace l1skeleton
{
namespace
{
constexpr std::uint64_t kMaxStride = std::uint64_t{1} << 62;
} // namespace

std::uint64_t
thinningFactor(double neighbors, double target)
{
  std::uint64_t k = 1;
  // Written so that a NaN count (every comparison false) gives 1.
  while (k < kMaxStride && neighbors / static_cast<double>(2 * k) >= target)
    k *= 2;
  return k;
}

std::vector<char>
thinCrowdedSamples(SampleState& s,
                   const std::vector<int>& indices,
                   const std::vector<int>& neighbors,
                   double target)
{
  std::vector<char> keep(indices.size(), 1);
  if (s.keep_stride.size() < s.size()) // a state built field by field
    s.keep_stride.resize(s.size(), 1);
  for (std::size_t e = 0; e < indices.size(); ++e) {
    const auto i = static_cast<std::size_t>(indices[e]);
    if (s.label[i] != SampleLabel::NonBranch)
      continue;
    const std::uint64_t k = thinningFactor(static_cast<double>(neighbors[e]), target);
    if (k == 1)
      continue;
    // Both are powers of two: the product is one too, capped where the strides would
    // overflow (a sample that survived 2^62 has nothing left to be thinned against).
    const std::uint64_t before = s.keep_stride[i];
    const std::uint64_t stride = before >= kMaxStride / k ? kMaxStride : before * k;
    if ((indexRank(static_cast<int>(i)) & (stride - 1)) != 0) {
      s.label[i] = SampleLabel::Removed;
      keep[e] = 0;
    }
    else
      s.keep_stride[i] = stride;
  }
  return keep;
}

} // namespace l1skeleton
} // namespace pcl
