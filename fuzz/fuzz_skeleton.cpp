/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * libFuzzer target: arbitrary bytes -> parameters and a point cloud -> L1MedialSkeleton.
 * compute() must never crash, hang or return an invalid skeleton: on true the skeleton
 * satisfies the invariants of pcl::CurveSkeleton, on false it is empty.
 *
 * Input layout (every byte string is a valid input; missing header bytes read as 0):
 *   [0]     flags: 1 no density weighting, 2 no re-centering, 4 Gaussian-mean attraction,
 *           8 inject a pcl::search::KdTree, 16 points as int16 (else raw float32),
 *           32 organized (width x height), 64 explicit indices, 128 explicit h0
 *   [1]     mu in [0, 0.6] (above 0.5 is invalid and must be refused)
 *   [2]     sample ratio in (0, 1/16]
 *   [3]     minimum sample count, byte mod 64 (0 is invalid)
 *   [4..7]  seed
 *   [8]     h0 factor, or with flag 128 h0 as a fraction of the bounding-box diagonal;
 *           also the width of an organized cloud
 *   [9]     sigma smoothing K, 1..16
 *   [10]    branch threshold in (1/3, 1)
 *   [11]    maximum number of stages, 1..64
 *   [12]    low 4 bits: maximum number of iterations per stage, 1..16; high 4 bits k: the
 *           relaxation of the contraction step, the default for k = 0, else
 *           1 + (k - 1) / 14 * 0.99 (1, the paper's step, to 1.99)
 *   [13..]  points: 3 x float32 (NaN, inf and denormals included) or 3 x int16 / 256
 *
 * The number of points and of samples is capped so that a run stays well under a second in
 * the instrumented build, which is 20 to 70 times slower than a release build: the contraction
 * costs samples x neighbours x iterations.
 */
#include <pcl_l1skeleton/l1_medial_skeleton.h>

#include <pcl/console/print.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <utility>

namespace
{
constexpr std::size_t kHeaderBytes = 13;
constexpr std::size_t kMaxPoints = 1000;

enum Flag : std::uint8_t
{
  kNoDensity = 1,
  kNoRecentering = 2,
  kGaussianMean = 4,
  kKdTree = 8,
  kInt16Points = 16,
  kOrganized = 32,
  kIndices = 64,
  kExplicitRadius = 128
};

/** \brief Report a broken invariant and stop: libFuzzer saves the input as a crash. */
[[noreturn]] void
fail(const char* what, std::size_t a = 0, std::size_t b = 0)
{
  std::fprintf(stderr, "fuzz_skeleton: invariant broken: %s (%zu, %zu)\n", what, a, b);
  std::abort();
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
decodePoints(const std::uint8_t* data, std::size_t size, bool int16)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  const std::size_t stride = int16 ? 6 : 12;
  const std::size_t n = std::min(size / stride, kMaxPoints);
  cloud->resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint8_t* p = data + j * stride;
    float xyz[3];
    if (int16) {
      for (int c = 0; c < 3; ++c) {
        std::int16_t v;
        std::memcpy(&v, p + 2 * c, sizeof(v));
        xyz[c] = static_cast<float>(v) / 256.0f;
      }
    }
    else
      std::memcpy(xyz, p, sizeof(xyz));
    (*cloud)[j] = pcl::PointXYZ(xyz[0], xyz[1], xyz[2]);
  }
  return cloud;
}

double
finiteDiagonal(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for (const auto& p : cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      lo = lo.cwiseMin(p.getVector3fMap().cast<double>());
      hi = hi.cwiseMax(p.getVector3fMap().cast<double>());
    }
  return (hi.array() >= lo.array()).all() ? (hi - lo).norm() : 0.0;
}

void
checkSkeleton(const pcl::CurveSkeleton& s, bool ok, std::size_t input_size)
{
  const std::size_t n = s.nodes.size();
  if (!ok) {
    if (n || !s.edges.empty() || !s.node_branch.empty() || !s.node_type.empty() ||
        !s.node_radius.empty() || !s.point_to_node.empty() || s.num_branches)
      fail("failed compute() left a non-empty skeleton", n, s.edges.size());
    return;
  }
  if (n == 0)
    fail("successful compute() without a node");
  if (s.node_branch.size() != n || s.node_type.size() != n || s.node_radius.size() != n)
    fail("per-node vectors not sized like the nodes", n, s.node_radius.size());
  if (s.point_to_node.size() != input_size)
    fail("point_to_node not sized like the input", s.point_to_node.size(), input_size);
  for (std::size_t v = 0; v < n; ++v) {
    if (!std::isfinite(s.nodes[v].x) || !std::isfinite(s.nodes[v].y) || !std::isfinite(s.nodes[v].z))
      fail("non-finite node", v);
    if (!std::isfinite(s.node_radius[v]) || s.node_radius[v] < 0.0f)
      fail("bad node radius", v);
    if (s.node_branch[v] < -1 || s.node_branch[v] >= s.num_branches)
      fail("branch id out of range", v, static_cast<std::size_t>(s.num_branches));
  }
  std::vector<int> degree(n, 0);
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (std::size_t e = 0; e < s.edges.size(); ++e) {
    const auto& vs = s.edges[e].vertices;
    if (vs.size() != 2)
      fail("edge without two vertices", e, vs.size());
    const auto a = static_cast<std::size_t>(vs[0]), b = static_cast<std::size_t>(vs[1]);
    if (a >= n || b >= n || a == b)
      fail("edge with an invalid or repeated node", a, b);
    if (!seen.emplace(std::min(a, b), std::max(a, b)).second)
      fail("edge listed twice", a, b);
    ++degree[a];
    ++degree[b];
  }
  for (std::size_t v = 0; v < n; ++v) {
    const auto expected = degree[v] == 0   ? pcl::SkeletonNodeType::Isolated
                          : degree[v] == 1 ? pcl::SkeletonNodeType::End
                          : degree[v] == 2 ? pcl::SkeletonNodeType::Interior
                                           : pcl::SkeletonNodeType::Junction;
    if (s.node_type[v] != expected)
      fail("node type does not match the degree", v, static_cast<std::size_t>(degree[v]));
  }
  for (std::size_t j = 0; j < input_size; ++j)
    if (s.point_to_node[j] < -1 || s.point_to_node[j] >= static_cast<int>(n))
      fail("point_to_node out of range", j, static_cast<std::size_t>(s.point_to_node[j]));
}
} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)quiet;

  std::uint8_t h[kHeaderBytes] = {};
  std::memcpy(h, data, std::min(size, kHeaderBytes));
  const std::uint8_t flags = h[0];
  const auto cloud = size > kHeaderBytes
                         ? decodePoints(data + kHeaderBytes, size - kHeaderBytes, flags & kInt16Points)
                         : pcl::PointCloud<pcl::PointXYZ>::Ptr(new pcl::PointCloud<pcl::PointXYZ>);
  if ((flags & kOrganized) && cloud->size() >= 2) {
    const std::uint32_t width = 1 + h[8] % std::min<std::size_t>(cloud->size(), 64);
    const std::uint32_t height = static_cast<std::uint32_t>(cloud->size() / width);
    cloud->resize(static_cast<std::size_t>(width) * height);
    cloud->width = width;
    cloud->height = height;
    cloud->is_dense = false;
  }

  pcl::L1MedialSkeleton<pcl::PointXYZ> skel;
  skel.setInputCloud(cloud);
  skel.setNumberOfThreads(1);
  skel.setDensityWeighting(!(flags & kNoDensity));
  skel.setRecentering(!(flags & kNoRecentering));
  skel.setAttractionWeight((flags & kGaussianMean) ? pcl::l1skeleton::AttractionWeight::GaussianMean
                                                    : pcl::l1skeleton::AttractionWeight::L1Median);
  if (flags & kKdTree)
    skel.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  skel.setMu(0.6 * h[1] / 255.0);
  skel.setSampleRatio((h[2] + 1) / 4096.0);
  skel.setMinSampleCount(h[3] % 64);
  std::uint32_t seed;
  std::memcpy(&seed, h + 4, sizeof(seed));
  skel.setSeed(seed);
  if (flags & kExplicitRadius)
    skel.setInitialRadius((h[8] + 1) / 256.0 * finiteDiagonal(*cloud));
  else
    skel.setInitialRadiusFactor(0.25 + h[8] / 64.0);
  skel.setSigmaSmoothingK(1 + h[9] % 16);
  skel.setBranchThreshold(1.0 / 3.0 + (h[10] + 1) / 257.0 * (2.0 / 3.0));
  skel.setMaxStages(1 + h[11] % 64);
  skel.setMaxIterationsPerStage(1 + h[12] % 16);
  if (h[12] >> 4)
    skel.setRelaxation(1.0 + ((h[12] >> 4) - 1) / 14.0 * 0.99);
  if (flags & kIndices) {
    // Skip every third point, and list the first one twice: repeated indices count once.
    auto indices = pcl::make_shared<pcl::Indices>();
    for (std::size_t j = 0; j < cloud->size(); ++j)
      if (j % 3 != 2)
        indices->push_back(static_cast<pcl::index_t>(j));
    if (!indices->empty())
      indices->push_back(indices->front());
    skel.setIndices(indices);
  }

  pcl::CurveSkeleton skeleton;
  const bool ok = skel.compute(skeleton);
  checkSkeleton(skeleton, ok, cloud->size());
  if (ok && (flags & kIndices))
    for (std::size_t j = 2; j < cloud->size(); j += 3)
      if (skeleton.point_to_node[j] != -1)
        fail("a point outside the indices maps to a node", j);
  return 0;
}
