/*
 * The PCL contract of pcl::L1MedialSkeleton: defaults of the paper's Table 1, paired
 * setters and getters, refusal of bad input with an empty result, the observer hook, an
 * injected search method, and the same result for every instantiated point type.
 */
#include "method_test_utils.h"

#include <pcl/search/kdtree.h>
#include <pcl/search/octree.h>

namespace
{
using l1test::syn::Shape;

TEST(ClassApi, DefaultsAreThePapers)
{
  const pcl::L1MedialSkeleton<pcl::PointXYZ> s;
  EXPECT_DOUBLE_EQ(s.getMu(), 0.35);
  EXPECT_DOUBLE_EQ(s.getInitialRadius(), 0.0) << "0 = automatic 2 d_bb / cbrt(N)";
  EXPECT_DOUBLE_EQ(s.getInitialRadiusFactor(), 2.0);
  EXPECT_DOUBLE_EQ(s.getRadiusGrowthRatio(), 0.5);
  EXPECT_DOUBLE_EQ(s.getMinRelativeRadiusGrowth(), 0.25);
  EXPECT_DOUBLE_EQ(s.getDensityRadiusRatio(), 0.5);
  EXPECT_EQ(s.getSigmaSmoothingK(), 5);
  EXPECT_DOUBLE_EQ(s.getBranchThreshold(), 0.9);
  EXPECT_DOUBLE_EQ(s.getTracingCosine(), -0.9);
  EXPECT_EQ(s.getMinBranchSize(), 5);
  EXPECT_TRUE(s.getDensityWeighting());
  EXPECT_TRUE(s.getRecentering());
  EXPECT_EQ(s.getAttractionWeight(), pcl::l1skeleton::AttractionWeight::L1Median);
  EXPECT_FALSE(s.getSearchMethod());
}

TEST(ClassApi, SettersAndGettersArePaired)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> s;
  s.setMu(0.2);
  s.setInitialRadius(0.3);
  s.setInitialRadiusFactor(1.0);
  s.setRadiusGrowthRatio(0.25);
  s.setMinRelativeRadiusGrowth(0.1);
  s.setDensityRadiusRatio(0.4);
  s.setSigmaSmoothingK(7);
  s.setBranchThreshold(0.85);
  s.setTracingCosine(-0.8);
  s.setMinBranchSize(6);
  s.setSampleCount(123);
  s.setSampleRatio(0.1);
  s.setMinSampleCount(50);
  s.setMaxIterationsPerStage(12);
  s.setConvergenceTolerance(1e-2);
  s.setRelaxation(1.25);
  s.setMaxStages(9);
  s.setDensityWeighting(false);
  s.setRecentering(false);
  s.setAttractionWeight(pcl::l1skeleton::AttractionWeight::GaussianMean);
  s.setSeed(42);
  s.setNumberOfThreads(3);
  EXPECT_DOUBLE_EQ(s.getMu(), 0.2);
  EXPECT_DOUBLE_EQ(s.getInitialRadius(), 0.3);
  EXPECT_DOUBLE_EQ(s.getInitialRadiusFactor(), 1.0);
  EXPECT_DOUBLE_EQ(s.getRadiusGrowthRatio(), 0.25);
  EXPECT_DOUBLE_EQ(s.getMinRelativeRadiusGrowth(), 0.1);
  EXPECT_DOUBLE_EQ(s.getDensityRadiusRatio(), 0.4);
  EXPECT_EQ(s.getSigmaSmoothingK(), 7);
  EXPECT_DOUBLE_EQ(s.getBranchThreshold(), 0.85);
  EXPECT_DOUBLE_EQ(s.getTracingCosine(), -0.8);
  EXPECT_EQ(s.getMinBranchSize(), 6);
  EXPECT_EQ(s.getSampleCount(), 123);
  EXPECT_DOUBLE_EQ(s.getSampleRatio(), 0.1);
  EXPECT_EQ(s.getMinSampleCount(), 50);
  EXPECT_EQ(s.getMaxIterationsPerStage(), 12);
  EXPECT_DOUBLE_EQ(s.getConvergenceTolerance(), 1e-2);
  EXPECT_DOUBLE_EQ(s.getRelaxation(), 1.25);
  EXPECT_EQ(s.getMaxStages(), 9);
  EXPECT_FALSE(s.getDensityWeighting());
  EXPECT_FALSE(s.getRecentering());
  EXPECT_EQ(s.getAttractionWeight(), pcl::l1skeleton::AttractionWeight::GaussianMean);
  EXPECT_EQ(s.getSeed(), 42u);
  EXPECT_EQ(s.getNumberOfThreads(), 3);
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
yCloud(std::size_t n = 6000)
{
  return l1test::toCloud(l1test::syn::makeScan(l1test::syn::makeShape(Shape::Y, 0), n, l1test::preset("clean"), 1));
}

TEST(ClassApi, BadInputGivesFalseAndAnEmptyResult)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> s;
  pcl::CurveSkeleton out;
  out.nodes.push_back(pcl::PointXYZ(1, 2, 3)); // must be cleared
  EXPECT_FALSE(s.compute(out)) << "no input cloud";
  EXPECT_TRUE(out.empty());

  s.setInputCloud(yCloud());
  for (const double mu : {-0.1, 0.5, 0.9}) {
    s.setMu(mu);
    EXPECT_FALSE(s.compute(out)) << "mu " << mu;
    EXPECT_TRUE(out.empty());
    EXPECT_TRUE(out.edges.empty());
  }
  s.setMu(0.35);
  s.setInitialRadius(-1.0);
  EXPECT_FALSE(s.compute(out));
  s.setInitialRadius(0.0);
  s.setBranchThreshold(1.5);
  EXPECT_FALSE(s.compute(out));
  s.setBranchThreshold(0.9);

  auto nan_cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  nan_cloud->push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  nan_cloud->push_back(pcl::PointXYZ(0, std::numeric_limits<float>::infinity(), 0));
  s.setInputCloud(nan_cloud);
  EXPECT_FALSE(s.compute(out)) << "no finite point";
  EXPECT_TRUE(out.empty());

  pcl::PointCloud<pcl::PointXYZ> nodes;
  std::vector<pcl::Vertices> edges;
  EXPECT_FALSE(s.compute(nodes, edges));
  EXPECT_TRUE(nodes.empty());
  EXPECT_TRUE(edges.empty());
}

TEST(ClassApi, ParameterMessagesNameTheParameter)
{
  pcl::l1skeleton::Parameters p;
  EXPECT_TRUE(p.validate().empty());
  p.mu = 0.5;
  EXPECT_NE(p.validate().find("mu"), std::string::npos);
  p = {};
  p.initial_radius = -2.0;
  EXPECT_NE(p.validate().find("initial radius"), std::string::npos);
  p = {};
  p.tracing_cosine = 0.5;
  EXPECT_NE(p.validate().find("tracing cosine"), std::string::npos);
  p = {};
  p.min_branch_size = 1;
  EXPECT_NE(p.validate().find("minimum branch size"), std::string::npos);
  p = {};
  p.sample_ratio = 0.0;
  EXPECT_NE(p.validate().find("sample ratio"), std::string::npos);
}

TEST(ClassApi, ObserverSeesEveryIterationAndStage)
{
  pcl::L1MedialSkeleton<pcl::PointXYZ> s;
  s.setInputCloud(yCloud());
  int iterations = 0, stages = 0;
  double last_h = 0.0;
  bool labels_ok = true, saw_branch = false;
  s.setObserver([&](const pcl::ContractionState& state) {
    ASSERT_NE(state.samples, nullptr);
    ASSERT_NE(state.labels, nullptr);
    labels_ok = labels_ok && state.samples->size() == state.labels->size();
    EXPECT_GE(state.h, last_h) << "h never shrinks";
    last_h = state.h;
    if (state.end_of_stage) {
      EXPECT_EQ(state.stage, stages);
      ++stages;
    }
    else
      ++iterations;
    for (const auto l : *state.labels)
      saw_branch = saw_branch || l == pcl::SampleLabel::Branch;
  });
  pcl::CurveSkeleton out;
  ASSERT_TRUE(s.compute(out));
  EXPECT_TRUE(labels_ok);
  EXPECT_GT(iterations, 0);
  EXPECT_GT(stages, 0);
  EXPECT_TRUE(saw_branch);
}

TEST(ClassApi, InjectedSearchMethodsGiveTheSameSkeleton)
{
  const auto cloud = yCloud();
  pcl::CurveSkeleton own, kdtree, octree;
  {
    pcl::L1MedialSkeleton<pcl::PointXYZ> s;
    s.setInputCloud(cloud);
    ASSERT_TRUE(s.compute(own));
  }
  {
    pcl::L1MedialSkeleton<pcl::PointXYZ> s;
    s.setInputCloud(cloud);
    auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    s.setSearchMethod(tree);
    ASSERT_TRUE(s.compute(kdtree));
    EXPECT_EQ(s.getSearchMethod(), tree);
  }
  {
    pcl::L1MedialSkeleton<pcl::PointXYZ> s;
    s.setInputCloud(cloud);
    s.setSearchMethod(pcl::make_shared<pcl::search::Octree<pcl::PointXYZ>>(0.05));
    ASSERT_TRUE(s.compute(octree));
  }
  // The searches find the same neighbours (up to float rounding at the radius, and the
  // order of summation): the same topology, and every node close to one of the other's.
  const auto counts = [](const pcl::CurveSkeleton& s) {
    int j = 0, e = 0;
    for (const auto t : s.node_type) {
      j += t == pcl::SkeletonNodeType::Junction;
      e += t == pcl::SkeletonNodeType::End;
    }
    return std::make_pair(j, e);
  };
  for (const auto* other : {&kdtree, &octree}) {
    l1test::expectValidSkeleton(*other, cloud->size());
    EXPECT_EQ(counts(*other), counts(own));
    EXPECT_EQ(other->edges.size() + own.nodes.size(), own.edges.size() + other->nodes.size());
    for (const auto& p : other->nodes) {
      double best = 1e9;
      for (const auto& q : own.nodes)
        best = std::min<double>(best, std::hypot(p.x - q.x, p.y - q.y, p.z - q.z));
      EXPECT_LT(best, 0.1) << "tube radius of the Y: 0.1";
    }
  }
}

// ---- every instantiated point type gives the skeleton of its coordinates --------------------
template <typename PointT>
class PointTypes : public ::testing::Test
{};
using Types = ::testing::Types<pcl::PointXYZ, pcl::PointXYZI, pcl::PointXYZRGB, pcl::PointXYZRGBA,
                               pcl::PointNormal, pcl::PointXYZRGBNormal>;
TYPED_TEST_SUITE(PointTypes, Types);

TYPED_TEST(PointTypes, SameSkeletonAsPointXYZ)
{
  const auto points = l1test::syn::makeScan(l1test::syn::makeShape(Shape::Y, 0), 5000, l1test::preset("noise"), 9);
  pcl::CurveSkeleton reference, typed;
  {
    pcl::L1MedialSkeleton<pcl::PointXYZ> s;
    s.setInputCloud(l1test::toCloud<pcl::PointXYZ>(points));
    ASSERT_TRUE(s.compute(reference));
  }
  pcl::L1MedialSkeleton<TypeParam> s;
  s.setInputCloud(l1test::toCloud<TypeParam>(points));
  ASSERT_TRUE(s.compute(typed));
  l1test::expectValidSkeleton(typed, points.size());
  ASSERT_EQ(typed.nodes.size(), reference.nodes.size());
  for (std::size_t v = 0; v < typed.nodes.size(); ++v) {
    EXPECT_EQ(typed.nodes[v].x, reference.nodes[v].x);
    EXPECT_EQ(typed.nodes[v].y, reference.nodes[v].y);
    EXPECT_EQ(typed.nodes[v].z, reference.nodes[v].z);
  }
  ASSERT_EQ(typed.edges.size(), reference.edges.size());
  for (std::size_t e = 0; e < typed.edges.size(); ++e)
    EXPECT_EQ(typed.edges[e].vertices, reference.edges[e].vertices);
}

} // namespace
