/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * PclSearchAdapter, the bridge from a user's pcl::search::Search to the method's queries,
 * against brute force in double precision: the same neighbours and exact distances over a
 * shifted copy of the points, points outside the used set dropped, and queries the float
 * search cannot take (not finite, beyond float's range) answered without PCL's assertion;
 * and the bounds on the clouds it can search at all, exactly at their edges.
 */
#include <pcl_l1skeleton/impl/pcl_search_adapter.hpp>

#include "unit/unit_test_utils.h"

#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace
{
using pcl::l1skeleton::PclSearchAdapter;
using pcl::l1skeleton::Points;
using unit::asSortedSet;
using unit::BruteForceSearch;
using unit::Random;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** \brief The user's side of the adapter: a float cloud, the compact double points
 *  (cloud - offset, for the used points only) and the map between them. Every third point
 *  is left out of the used set, as compute() leaves out non-finite points. */
struct UsedPoints
{
  Cloud::Ptr cloud{new Cloud};
  Points points;
  std::vector<int> compact_of_input;
  pcl::Indices used;
  Eigen::Vector3d offset;

  UsedPoints(const Points& user_points, const Eigen::Vector3d& shift) : offset(shift)
  {
    for (std::size_t j = 0; j < user_points.size(); ++j) {
      const Eigen::Vector3f p = user_points[j].cast<float>();
      cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
      const bool use = j % 3 != 2;
      compact_of_input.push_back(use ? static_cast<int>(points.size()) : -1);
      if (use) {
        used.push_back(static_cast<pcl::index_t>(j));
        points.push_back(p.cast<double>() - offset);
      }
    }
  }

  void
  connect(const pcl::search::Search<pcl::PointXYZ>::Ptr& tree) const
  {
    tree->setInputCloud(cloud, pcl::make_shared<const pcl::Indices>(used));
  }
};

/** \brief A pcl::search::Search that answers in double precision by brute force and, as
 *  PCL's own searches do, refuses a query that is not finite (by throwing, so that a test
 *  sees it instead of aborting). */
class FiniteQueriesOnly : public pcl::search::Search<pcl::PointXYZ>
{
public:
  FiniteQueriesOnly() : pcl::search::Search<pcl::PointXYZ>("FiniteQueriesOnly", false) {}

  int
  nearestKSearch(const pcl::PointXYZ&, int, pcl::Indices&, std::vector<float>&) const override
  {
    throw std::logic_error("not used by this test");
  }

  int
  radiusSearch(const pcl::PointXYZ& point,
               double radius,
               pcl::Indices& k_indices,
               std::vector<float>& k_sqr_distances,
               unsigned int = 0) const override
  {
    if (!point.getVector3fMap().allFinite())
      throw std::invalid_argument("query not finite");
    k_indices.clear();
    k_sqr_distances.clear();
    const Eigen::Vector3d q = point.getVector3fMap().cast<double>();
    for (const auto j : *indices_) {
      const Eigen::Vector3d p = (*input_)[static_cast<std::size_t>(j)].getVector3fMap().cast<double>();
      const double d2 = (p - q).squaredNorm();
      if (d2 <= radius * radius) {
        k_indices.push_back(j);
        k_sqr_distances.push_back(static_cast<float>(d2));
      }
    }
    return static_cast<int>(k_indices.size());
  }
};

TEST(PclSearchAdapter, MatchesBruteForceOverTheShiftedUsedPoints)
{
  for (const std::uint64_t seed : {1u, 2u}) {
    // Far from the origin, as a georeferenced scan: the adapter shifts queries back.
    const Eigen::Vector3d centre(1000.0, -2000.0, 500.0);
    Points user_points = unit::boxCloud(600, -1.0, 1.0, seed);
    for (auto& p : user_points)
      p += centre;
    const UsedPoints setup(user_points, centre);
    const auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    setup.connect(tree);
    const PclSearchAdapter<pcl::PointXYZ> adapter(tree, setup.points, setup.compact_of_input,
                                                  setup.offset);
    const BruteForceSearch brute(setup.points);
    EXPECT_EQ(adapter.size(), setup.points.size());
    Random rng(seed + 10);
    std::vector<int> ai, bi;
    std::vector<double> ad, bd;
    for (int q = 0; q < 40; ++q) {
      const Eigen::Vector3d query =
          q % 4 == 0 ? setup.points[rng.index(setup.points.size())] : rng.inBox(-1.5, 1.5);
      for (const double r : {0.01, 0.1, 0.3, 1.0, 5.0}) {
        adapter.radiusSearch(query, r, ai, ad);
        brute.radiusSearch(query, r, bi, bd);
        ASSERT_EQ(asSortedSet(ai, ad), asSortedSet(bi, bd))
            << "seed " << seed << " radius " << r;
      }
      for (const int k : {1, 5, 30}) {
        adapter.nearestKSearch(query, k, ai, ad);
        brute.nearestKSearch(query, k, bi, bd);
        ASSERT_EQ(asSortedSet(ai, ad), asSortedSet(bi, bd)) << "seed " << seed << " k " << k;
      }
    }
  }
}

TEST(PclSearchAdapter, QueryThatIsNotFiniteFindsNothingWithoutAsserting)
{
  const Points user_points = unit::boxCloud(100, -1.0, 1.0, 4);
  const UsedPoints setup(user_points, Eigen::Vector3d::Zero());
  const auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  setup.connect(tree);
  const PclSearchAdapter<pcl::PointXYZ> adapter(tree, setup.points, setup.compact_of_input,
                                                setup.offset);
  std::vector<int> indices{7};
  std::vector<double> distances{1.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d queries[] = {Eigen::Vector3d(nan, 0.0, 0.0), Eigen::Vector3d(0.0, inf, 0.0)};
  for (const Eigen::Vector3d& query : queries) {
    adapter.radiusSearch(query, 10.0, indices, distances);
    EXPECT_TRUE(indices.empty() && distances.empty());
    indices.assign(1, 7);
    adapter.nearestKSearch(query, 3, indices, distances);
    EXPECT_TRUE(indices.empty() && distances.empty());
  }
}

TEST(PclSearchAdapter, QueryBeyondTheFloatRangeIsClampedAndFindsItsNeighbours)
{
  // Points at the edge of float's range and queries a little beyond it in double (a tube
  // walk looks one radius past an end): as float the queries would be infinite. Clamped to
  // the range they are no farther from any point, so a search that honours the radius
  // finds every true neighbour, and the exact distances sift out the rest.
  const double top = std::numeric_limits<float>::max();
  Points user_points;
  for (int i = 0; i < 30; ++i)
    user_points.emplace_back(top * (1.0 - 0.01 * i), top * 0.02 * (i % 5), -top * 0.5);
  const UsedPoints setup(user_points, Eigen::Vector3d::Zero());
  const auto search = pcl::make_shared<FiniteQueriesOnly>();
  setup.connect(search);
  const PclSearchAdapter<pcl::PointXYZ> adapter(search, setup.points, setup.compact_of_input,
                                                setup.offset);
  const BruteForceSearch brute(setup.points);
  std::vector<int> ai, bi;
  std::vector<double> ad, bd;
  for (const double beyond : {1.05, 1.2}) {
    const Eigen::Vector3d query(top * beyond, 0.03 * top, -top * 0.5);
    ASSERT_FALSE(std::isfinite(static_cast<float>(query.x())));
    for (const double r : {0.1 * top, 0.25 * top, 0.5 * top}) {
      ASSERT_NO_THROW(adapter.radiusSearch(query, r, ai, ad));
      brute.radiusSearch(query, r, bi, bd);
      EXPECT_EQ(asSortedSet(ai, ad), asSortedSet(bi, bd))
          << "beyond " << beyond << " radius " << r;
    }
  }
  // The case is not vacuous: the widest query finds points.
  EXPECT_FALSE(bi.empty());
}

TEST(PclSearchAdapter, CanHoldCloudsExactlyUpToItsBounds)
{
  using pcl::l1skeleton::injectedSearchCanHold;
  using pcl::l1skeleton::kMaxInjectedSearchCoordinate;
  using pcl::l1skeleton::kMaxInjectedSearchExtent;
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  // The diagonal: 2^60 is held, the next double above it is not, in any direction.
  EXPECT_TRUE(injectedSearchCanHold(origin, kMaxInjectedSearchExtent * x));
  const double above_extent = std::nextafter(kMaxInjectedSearchExtent, HUGE_VAL);
  EXPECT_FALSE(injectedSearchCanHold(origin, above_extent * x));
  const Eigen::Vector3d diagonal_corner = Eigen::Vector3d::Constant(0.6 * kMaxInjectedSearchExtent);
  EXPECT_FALSE(injectedSearchCanHold(origin, diagonal_corner)); // 1.04 * 2^60 across
  EXPECT_TRUE(injectedSearchCanHold(-0.5 * kMaxInjectedSearchExtent * x, 0.5 * kMaxInjectedSearchExtent * x));
  // The coordinates: a tiny box at 2^126 is held, one just beyond it (or at -beyond) is not.
  const Eigen::Vector3d at_bound = kMaxInjectedSearchCoordinate * x;
  EXPECT_TRUE(injectedSearchCanHold(at_bound, at_bound));
  const Eigen::Vector3d beyond = std::nextafter(kMaxInjectedSearchCoordinate, HUGE_VAL) * x;
  EXPECT_FALSE(injectedSearchCanHold(beyond, beyond));
  EXPECT_FALSE(injectedSearchCanHold(-beyond, -beyond));
  // A NaN bound is never held.
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(injectedSearchCanHold(origin, nan));
  EXPECT_FALSE(injectedSearchCanHold(nan, origin));
}
} // namespace
