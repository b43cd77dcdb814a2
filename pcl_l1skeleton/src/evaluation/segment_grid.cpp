/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/evaluation/segment_grid.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
namespace
{
// About 4 MB of cell offsets at most; a query then visits few empty cells even when the
// segments fill a small part of their bounding box.
constexpr double kMaxCells = 1 << 20;
// Far queries are clamped to this cell coordinate so that the ring arithmetic fits in 64 bits.
constexpr std::int64_t kMaxCellCoordinate = std::int64_t(1) << 40;

double
cellCount(const Eigen::Vector3d& extent, double cell)
{
  double count = 1.0;
  for (int axis = 0; axis < 3; ++axis)
    count *= std::floor(extent[axis] / cell) + 1.0;
  return count;
}
} // namespace

void
SegmentGrid::build(const std::vector<Eigen::Vector3d>& starts,
                   const std::vector<Eigen::Vector3d>& ends)
{
  starts_ = starts;
  ends_ = ends;
  starts_.resize(std::min(starts.size(), ends.size()));
  ends_.resize(starts_.size());
  cell_start_.clear();
  cell_segments_.clear();
  dims_[0] = dims_[1] = dims_[2] = 0;

  std::vector<int> valid;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  double total_length = 0.0;
  for (std::size_t i = 0; i < starts_.size(); ++i) {
    if (!starts_[i].allFinite() || !ends_[i].allFinite())
      continue;
    valid.push_back(static_cast<int>(i));
    lo = lo.cwiseMin(starts_[i]).cwiseMin(ends_[i]);
    hi = hi.cwiseMax(starts_[i]).cwiseMax(ends_[i]);
    total_length += (ends_[i] - starts_[i]).norm();
  }
  if (valid.empty())
    return;

  // Cells about one segment long keep both the cells per segment and the segments per cell
  // small; the cap on the cell count wins for sparse sets in a large box.
  const Eigen::Vector3d extent = hi - lo;
  double cell = total_length / static_cast<double>(valid.size());
  if (!(cell > 0.0))
    cell = extent.maxCoeff() / 16.0;
  if (!(cell > 0.0))
    cell = 1.0;
  cell = std::max(cell, std::cbrt(extent.prod() / kMaxCells));
  while (cellCount(extent, cell) > kMaxCells)
    cell *= 1.25;
  cell_ = cell;
  origin_ = lo;
  for (int axis = 0; axis < 3; ++axis)
    dims_[axis] = static_cast<std::int64_t>(std::floor(extent[axis] / cell_)) + 1;

  // Each segment goes into the cells of the boxes of its pieces of at most one cell length;
  // the boxes are padded so that rounding cannot put a point of the segment outside them.
  std::vector<std::pair<std::uint32_t, int>> entries;
  const double pad = 1e-9 * cell_;
  for (const int s : valid) {
    const Eigen::Vector3d& a = starts_[s];
    const Eigen::Vector3d d = ends_[s] - a;
    const int pieces = std::max(1, static_cast<int>(std::ceil(d.norm() / cell_)));
    for (int k = 0; k < pieces; ++k) {
      const Eigen::Vector3d p0 = a + (static_cast<double>(k) / pieces) * d;
      const Eigen::Vector3d p1 = a + (static_cast<double>(k + 1) / pieces) * d;
      std::int64_t first[3], last[3];
      for (int axis = 0; axis < 3; ++axis) {
        const double low = std::min(p0[axis], p1[axis]) - pad - origin_[axis];
        const double high = std::max(p0[axis], p1[axis]) + pad - origin_[axis];
        first[axis] = std::clamp<std::int64_t>(
            static_cast<std::int64_t>(std::floor(low / cell_)), 0, dims_[axis] - 1);
        last[axis] = std::clamp<std::int64_t>(
            static_cast<std::int64_t>(std::floor(high / cell_)), 0, dims_[axis] - 1);
      }
      for (std::int64_t x = first[0]; x <= last[0]; ++x)
        for (std::int64_t y = first[1]; y <= last[1]; ++y)
          for (std::int64_t z = first[2]; z <= last[2]; ++z)
            entries.emplace_back(static_cast<std::uint32_t>((x * dims_[1] + y) * dims_[2] + z), s);
    }
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());

  const std::size_t num_cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  cell_start_.assign(num_cells + 1, 0);
  for (const auto& entry : entries)
    ++cell_start_[entry.first + 1];
  for (std::size_t c = 0; c < num_cells; ++c)
    cell_start_[c + 1] += cell_start_[c];
  cell_segments_.reserve(entries.size());
  for (const auto& entry : entries)
    cell_segments_.push_back(entry.second);
}

std::int64_t
SegmentGrid::cellCoordinate(double x, int axis) const
{
  const double c = std::floor((x - origin_[axis]) / cell_);
  return static_cast<std::int64_t>(std::clamp(c,
                                              -static_cast<double>(kMaxCellCoordinate),
                                              static_cast<double>(kMaxCellCoordinate)));
}

SegmentGrid::Hit
SegmentGrid::nearest(const Eigen::Vector3d& query) const
{
  Hit best;
  if (cell_start_.empty() || !query.allFinite())
    return best;

  std::int64_t q[3], first_ring = 0, last_ring = 0;
  for (int axis = 0; axis < 3; ++axis) {
    q[axis] = cellCoordinate(query[axis], axis);
    const std::int64_t top = dims_[axis] - 1;
    first_ring = std::max(first_ring, std::max(-q[axis], q[axis] - top));
    last_ring = std::max(last_ring, std::max(q[axis], top - q[axis]));
  }

  const auto visit = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    const std::size_t c = static_cast<std::size_t>((x * dims_[1] + y) * dims_[2] + z);
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const int s = cell_segments_[k];
      double t = 0.0;
      const double d = pointSegmentSqrDistance(query, starts_[s], ends_[s], t);
      if (d < best.sqr_distance || (d == best.sqr_distance && s < best.segment))
        best = Hit{s, t, d};
    }
  };

  for (std::int64_t ring = first_ring; ring <= last_ring; ++ring) {
    // Ring `ring`: the cells whose largest coordinate difference to q is exactly ring.
    const std::int64_t x0 = std::max<std::int64_t>(0, q[0] - ring);
    const std::int64_t x1 = std::min(dims_[0] - 1, q[0] + ring);
    const std::int64_t y0 = std::max<std::int64_t>(0, q[1] - ring);
    const std::int64_t y1 = std::min(dims_[1] - 1, q[1] + ring);
    const std::int64_t z0 = std::max<std::int64_t>(0, q[2] - ring);
    const std::int64_t z1 = std::min(dims_[2] - 1, q[2] + ring);
    for (std::int64_t x = x0; x <= x1; ++x)
      for (std::int64_t y = y0; y <= y1; ++y) {
        if (std::abs(x - q[0]) == ring || std::abs(y - q[1]) == ring) {
          for (std::int64_t z = z0; z <= z1; ++z)
            visit(x, y, z);
          continue;
        }
        if (q[2] - ring >= 0 && q[2] - ring < dims_[2])
          visit(x, y, q[2] - ring);
        if (ring > 0 && q[2] + ring >= 0 && q[2] + ring < dims_[2])
          visit(x, y, q[2] + ring);
      }
    // A segment met only in later rings is at least ring cells away; strictly farther than
    // the best keeps the lowest-index tie-break exact.
    const double bound = static_cast<double>(ring) * cell_;
    if (best.segment >= 0 && best.sqr_distance < bound * bound)
      break;
  }
  return best;
}

void
SegmentGrid::within(const Eigen::Vector3d& query, double radius, std::vector<Hit>& hits) const
{
  hits.clear();
  if (cell_start_.empty() || !query.allFinite() || !(radius >= 0.0) || !std::isfinite(radius))
    return;
  std::int64_t first[3], last[3];
  for (int axis = 0; axis < 3; ++axis) {
    first[axis] = std::max<std::int64_t>(0, cellCoordinate(query[axis] - radius, axis));
    last[axis] = std::min(dims_[axis] - 1, cellCoordinate(query[axis] + radius, axis));
    if (first[axis] > last[axis])
      return; // the ball misses the grid
  }
  const double r2 = radius * radius;
  for (std::int64_t x = first[0]; x <= last[0]; ++x)
    for (std::int64_t y = first[1]; y <= last[1]; ++y)
      for (std::int64_t z = first[2]; z <= last[2]; ++z) {
        const std::size_t c = static_cast<std::size_t>((x * dims_[1] + y) * dims_[2] + z);
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const int s = cell_segments_[k];
          double t = 0.0;
          const double d = pointSegmentSqrDistance(query, starts_[s], ends_[s], t);
          if (d <= r2)
            hits.push_back(Hit{s, t, d});
        }
      }
  // A segment lies in every cell it passes through: keep it once.
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.segment < b.segment; });
  hits.erase(std::unique(hits.begin(), hits.end(),
                         [](const Hit& a, const Hit& b) { return a.segment == b.segment; }),
             hits.end());
}

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
