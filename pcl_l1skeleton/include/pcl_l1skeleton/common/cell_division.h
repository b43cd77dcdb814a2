/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <cmath>
#include <cstdint>

namespace pcl
{
namespace l1skeleton
{
/** \brief floor(x) as an integer, clamped to [lo, hi] (x NaN: lo).
 *
 * The same as clamping std::floor(x), without the library call that baseline x86-64 (no
 * SSE4.1 rounding) makes of it. The clamp also keeps the conversion defined for a huge or
 * infinite x. */
inline std::int64_t
clampedFloor(double x, std::int64_t lo, std::int64_t hi)
{
  if (!(x >= static_cast<double>(lo)))
    return lo;
  if (!(x < static_cast<double>(hi)))
    return hi;
  const auto i = static_cast<std::int64_t>(x); // toward zero; x >= lo >= -2^53 here
  return static_cast<double>(i) > x ? i - 1 : i;
}

/** \brief The cell of a coordinate, floor(x / cell) clamped, as a grid computes it for
 *  every point it buckets and twice for every row of cells a query visits.
 *
 * cellOf(x, lo, hi) is exactly clampedFloor(x / cell, lo, hi), the integer of the
 * correctly rounded quotient, so that a query and the bucketing agree on every boundary.
 * It multiplies by the rounded inverse instead of dividing (a division costs as much as
 * ten multiplications, and the divider also serves the rows' square roots). The product
 * is within 3.4e-16 |x / cell| of the rounded quotient (one rounding each for the inverse,
 * the product and the quotient), so the two have the same floor unless an integer lies
 * that close to the product: only then, about once in a trillion for coordinates
 * spread over cells, is the division done. */
class CellDivision
{
public:
  /** \param[in] cell the cell size, > 0 and finite */
  explicit CellDivision(double cell) : cell_(cell), inverse_(1.0 / cell)
  {
    // A subnormal or infinite inverse has no relative error bound: always divide.
    fast_ = std::isnormal(inverse_);
  }

  double
  cell() const
  {
    return cell_;
  }

  /** \brief clampedFloor(x / cell(), lo, hi), bit for bit. */
  std::int64_t
  cellOf(double x, std::int64_t lo, std::int64_t hi) const
  {
    return cellOf(x, lo, hi, marginFor(std::abs(x)));
  }

  /** \brief The margin for cellOf(x, lo, hi, margin) good for every |x| <= bound: 0 (always
   *  divide) when there is none. */
  double
  marginFor(double bound) const
  {
    // |x / cell| < 2^31: the truncation is defined and the fraction exact. The margin, about
    // 3 times the error bound of the product, is at least 1e-15, so a product that is a
    // subnormal number or zero (which may have lost the sign of a tiny quotient's floor)
    // always goes to the division.
    const double quotient = bound * inverse_;
    return fast_ && quotient < 2147483648.0 ? 1e-15 * (quotient + 1.0) : 0.0;
  }

  /** \brief cellOf(x, lo, hi) for |x| <= the bound that margin was made for: one margin
   *  serves every coordinate of a query. */
  std::int64_t
  cellOf(double x, std::int64_t lo, std::int64_t hi, double margin) const
  {
    const double a = x * inverse_;
    if (margin > 0.0) {
      const auto i = static_cast<std::int64_t>(a); // toward zero
      const double fraction = std::abs(a - static_cast<double>(i)); // exact, in [0, 1)
      if (fraction > margin && 1.0 - fraction > margin) {
        const std::int64_t f = a < 0.0 ? i - 1 : i; // a is no integer here
        return f < lo ? lo : (f > hi ? hi : f);
      }
    }
    return clampedFloor(x / cell_, lo, hi);
  }

private:
  double cell_;
  double inverse_;
  bool fast_ = false;
};

} // namespace l1skeleton
} // namespace pcl
