/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/random.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <vector>

using pcl::l1skeleton::synthetic::deriveSeed;
using pcl::l1skeleton::synthetic::Random;

TEST(SyntheticRandom, UniformIsTheTop53BitsOfTheStandardEngine)
{
  // std::mt19937_64 is fully specified by the standard: our mapping must use it as is.
  std::mt19937_64 reference(42);
  Random rng(42);
  for (int i = 0; i < 1000; ++i) {
    const double expected = static_cast<double>(reference() >> 11) / 9007199254740992.0;
    EXPECT_EQ(rng.uniform(), expected);
  }
}

TEST(SyntheticRandom, EngineMatchesTheStandardsCheckValue)
{
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64 (seed 5489).
  Random rng(5489u);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i)
    x = rng.raw();
  EXPECT_EQ(x, 9981545732273789042ULL);
}

TEST(SyntheticRandom, UniformStaysInItsRangeWithTheRightMoments)
{
  Random rng(1);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(25.0 / 12.0 / n));
  EXPECT_NEAR(var, 25.0 / 12.0, 0.02 * 25.0 / 12.0);
}

TEST(SyntheticRandom, IndexCoversItsRangeEvenly)
{
  Random rng(2);
  const std::size_t k = 7;
  const int n = 70000;
  std::vector<int> counts(k, 0);
  for (int i = 0; i < n; ++i) {
    const std::size_t j = rng.index(k);
    ASSERT_LT(j, k);
    ++counts[j];
  }
  const double expected = static_cast<double>(n) / k;
  for (const int c : counts)
    EXPECT_NEAR(c, expected, 5.0 * std::sqrt(expected));
  EXPECT_EQ(rng.index(1), 0u);
  EXPECT_EQ(rng.index(0), 0u);
  // A range that is not a power of two and close to 2^64 must still stay in range.
  const std::size_t huge = std::numeric_limits<std::size_t>::max() / 3 * 2;
  for (int i = 0; i < 100; ++i)
    EXPECT_LT(rng.index(huge), huge);
}

TEST(SyntheticRandom, NormalHasUnitVarianceAndGaussianTails)
{
  Random rng(3);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond2 += std::abs(x) > 2.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1); // kurtosis of a Gaussian
  const double p2 = std::erfc(2.0 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(beyond2) / n, p2, 5.0 * std::sqrt(p2 / n));
}

TEST(SyntheticRandom, UnitVectorsAreUniformOnTheSphere)
{
  Random rng(4);
  const int n = 100000;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<int> bands(4, 0); // Archimedes: z is uniform on [-1, 1]
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v = rng.unitVector();
    ASSERT_NEAR(v.norm(), 1.0, 1e-12);
    mean += v / n;
    ++bands[std::min(3, static_cast<int>((v.z() + 1.0) * 2.0))];
  }
  EXPECT_LT(mean.norm(), 5.0 * std::sqrt(1.0 / n));
  for (const int b : bands)
    EXPECT_NEAR(b, n / 4.0, 5.0 * std::sqrt(n / 4.0));
}

TEST(SyntheticRandom, UnitCircleIsUniformInAngle)
{
  Random rng(5);
  const int n = 80000;
  std::vector<int> sectors(8, 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d v = rng.unitCircle();
    ASSERT_NEAR(v.norm(), 1.0, 1e-12);
    const double a = std::atan2(v.y(), v.x()) + M_PI;
    ++sectors[std::min(7, static_cast<int>(a / (M_PI / 4.0)))];
  }
  for (const int s : sectors)
    EXPECT_NEAR(s, n / 8.0, 5.0 * std::sqrt(n / 8.0));
}

TEST(SyntheticRandom, DerivedSeedsDifferAcrossSeedsAndStreams)
{
  std::set<std::uint64_t> seen;
  for (std::uint64_t seed = 0; seed < 50; ++seed)
    for (std::uint64_t stream = 0; stream < 10; ++stream)
      seen.insert(deriveSeed(seed, stream));
  EXPECT_EQ(seen.size(), 500u);
  EXPECT_EQ(deriveSeed(7, 3), deriveSeed(7, 3));
}
