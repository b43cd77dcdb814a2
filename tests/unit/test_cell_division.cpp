/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * CellDivision against the division it replaces: cellOf(x, lo, hi) must be
 * clampedFloor(x / cell, lo, hi) bit for bit, above all where the quotient is at or next
 * to an integer (the points on cell boundaries, which a grid and its queries must put in
 * the same cell), and clampedFloor against std::floor.
 */
#include <pcl_l1skeleton/common/cell_division.h>

#include "unit/unit_test_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace
{
using pcl::l1skeleton::CellDivision;
using pcl::l1skeleton::clampedFloor;
using unit::Random;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kLo = -(std::int64_t{1} << 40), kHi = std::int64_t{1} << 40;

// Cell sizes with inexact inverses, and extreme ones whose inverse is not normal.
const std::vector<double> kCells = {1.0,   0.1,     1.0 / 3.0, 0.25 * 0.0137, 7.3e-5, 12345.678,
                                    1e-9,  3.7e12,  1e-300,    1e300,         4e-320, 0.5 * 1.7e308};

// x near the multiples k * cell: the products most likely to round across an integer.
std::vector<double>
boundaryCoordinates(double cell, Random& rng)
{
  std::vector<double> xs;
  for (int n = 0; n < 400; ++n) {
    const double k = std::floor(rng.uniform(-3e6, 3e6)) * (n % 4 == 0 ? 1e-3 : 1.0);
    double x = k * cell;
    // The neighbours of k * cell, and the doubles around the rounded product.
    for (int step = 0; step < 4; ++step) {
      xs.push_back(x);
      xs.push_back(-x);
      x = std::nextafter(x, kInf);
    }
    x = k * cell;
    for (int step = 0; step < 4; ++step) {
      x = std::nextafter(x, -kInf);
      xs.push_back(x);
    }
  }
  return xs;
}

std::int64_t
reference(double x, double cell, std::int64_t lo, std::int64_t hi)
{
  return clampedFloor(x / cell, lo, hi);
}

TEST(CellDivision, ClampedFloorIsTheClampedStdFloor)
{
  Random rng(1);
  for (int n = 0; n < 20000; ++n) {
    const double x = rng.uniform(-1e6, 1e6) * (n % 3 == 0 ? 1e-6 : 1.0);
    const double floored = std::floor(x);
    for (const auto& [lo, hi] : {std::pair<std::int64_t, std::int64_t>{kLo, kHi}, {-5, 5}, {0, 0}}) {
      const std::int64_t expected =
          floored < static_cast<double>(lo) ? lo
                                            : (floored > static_cast<double>(hi) ? hi
                                                                                 : static_cast<std::int64_t>(floored));
      ASSERT_EQ(clampedFloor(x, lo, hi), expected) << x;
    }
  }
  EXPECT_EQ(clampedFloor(std::numeric_limits<double>::quiet_NaN(), -3, 4), -3);
  EXPECT_EQ(clampedFloor(kInf, -3, 4), 4);
  EXPECT_EQ(clampedFloor(-kInf, -3, 4), -3);
  EXPECT_EQ(clampedFloor(-0.0, -3, 4), 0);
  EXPECT_EQ(clampedFloor(-1e-300, -3, 4), -1);
}

TEST(CellDivision, CellOfIsTheCorrectlyRoundedQuotientsFloorAtCellBoundaries)
{
  Random rng(2);
  for (const double cell : kCells) {
    const CellDivision division(cell);
    for (const double x : boundaryCoordinates(cell, rng)) {
      ASSERT_EQ(division.cellOf(x, kLo, kHi), reference(x, cell, kLo, kHi))
          << "x " << x << " cell " << cell;
      ASSERT_EQ(division.cellOf(x, -7, 9), reference(x, cell, -7, 9)) << "x " << x << " cell " << cell;
    }
  }
}

TEST(CellDivision, CellOfIsTheCorrectlyRoundedQuotientsFloorEverywhere)
{
  Random rng(3);
  for (const double cell : kCells) {
    const CellDivision division(cell);
    for (int n = 0; n < 20000; ++n) {
      // Spread over many cells, within a few cells of 0, tiny, and beyond 2^31 cells.
      const double scale = n % 4 == 0 ? 1e5 : (n % 4 == 1 ? 3.0 : (n % 4 == 2 ? 1e-200 : 1e12));
      const double x = rng.uniform(-1.0, 1.0) * scale * cell;
      ASSERT_EQ(division.cellOf(x, kLo, kHi), reference(x, cell, kLo, kHi))
          << "x " << x << " cell " << cell;
    }
  }
}

TEST(CellDivision, SpecialValuesGoThroughTheDivision)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double denormal = std::numeric_limits<double>::denorm_min();
  for (const double cell : kCells) {
    const CellDivision division(cell);
    for (const double x : {0.0, -0.0, denormal, -denormal, 1e-310, -1e-310, nan, kInf, -kInf,
                           std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()})
      ASSERT_EQ(division.cellOf(x, -7, 9), reference(x, cell, -7, 9)) << "x " << x << " cell " << cell;
  }
}

TEST(CellDivision, OneMarginServesEveryCoordinateWithinItsBound)
{
  Random rng(4);
  for (const double cell : kCells) {
    const CellDivision division(cell);
    for (const double bound : {cell * 37.5, cell * 1e-3, cell * 3e9, kInf}) {
      const double margin = division.marginFor(bound);
      std::vector<double> xs = boundaryCoordinates(cell, rng);
      for (int n = 0; n < 2000; ++n)
        xs.push_back(rng.uniform(-1.0, 1.0) * bound);
      for (const double x : xs) {
        if (!(std::abs(x) <= bound))
          continue;
        ASSERT_EQ(division.cellOf(x, kLo, kHi, margin), reference(x, cell, kLo, kHi))
            << "x " << x << " cell " << cell << " bound " << bound;
      }
    }
  }
  // No margin (always divide) where the product's truncation would not be defined.
  EXPECT_EQ(CellDivision(1.0).marginFor(3e9), 0.0);
  EXPECT_EQ(CellDivision(1.0).marginFor(kInf), 0.0);
  EXPECT_EQ(CellDivision(4e-320).marginFor(1.0), 0.0);
  EXPECT_GT(CellDivision(1.0).marginFor(1e3), 0.0);
}

} // namespace
