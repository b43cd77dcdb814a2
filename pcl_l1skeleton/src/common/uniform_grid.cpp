/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/cell_division.h>
#include <pcl_l1skeleton/common/uniform_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// A dense cell array is used while it is at most this many times larger than the point
// count (plus a constant): beyond it the occupied cells are kept as sorted keys instead.
constexpr std::int64_t kDenseCellsPerPoint = 8;
constexpr std::int64_t kDenseCellsConstant = 1 << 16;
// Cell coordinates are clamped to this range so that keys never overflow.
constexpr std::int64_t kMaxCellCoordinate = (std::int64_t{1} << 20) - 1;

} // namespace

void
UniformGrid::build(const Points& points, double cell_size)
{
  owned_ = points;
  pts_ = &owned_;
  index(cell_size, true);
}

void
UniformGrid::buildView(const Points& points, double cell_size, bool sorted_copy)
{
  owned_.clear();
  pts_ = &points;
  index(cell_size, sorted_copy);
}

void
UniformGrid::buildRunsOnly(const Points& points, double cell_size)
{
  owned_.clear();
  pts_ = &points;
  index(cell_size, false);
  pts_ = nullptr; // the caller's points may go away; queries by position need none
}

void
UniformGrid::index(double cell_size, bool keep_coordinates)
{
  const Points& pts = *pts_;
  double cell = (cell_size > 0.0 && std::isfinite(cell_size)) ? cell_size : 1.0;
  division_ = CellDivision(cell); // again below if the cell grows
  cell_start_.clear();
  sorted_.clear();
  sorted_points_.clear();
  keys_.clear();
  key_start_.clear();

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(std::numeric_limits<double>::lowest());
  std::size_t finite = 0;
  for (const auto& p : pts) {
    if (!p.allFinite())
      continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    ++finite;
  }
  lo_ = lo;
  hi_ = hi;
  if (finite == 0) {
    dims_[0] = dims_[1] = dims_[2] = 0;
    return;
  }
  // Grow the cell until the grid's extent fits the coordinate range (huge spreads of
  // points with a tiny cell would otherwise overflow the keys).
  for (int axis = 0; axis < 3; ++axis)
    while ((hi[axis] - lo[axis]) / cell >= static_cast<double>(kMaxCellCoordinate))
      cell *= 2.0;
  origin_ = lo;
  division_ = CellDivision(cell);
  for (int axis = 0; axis < 3; ++axis)
    dims_[axis] = static_cast<std::int64_t>(std::floor((hi[axis] - lo[axis]) / cell)) + 1;

  const double cells = static_cast<double>(dims_[0]) * static_cast<double>(dims_[1]) *
                       static_cast<double>(dims_[2]);
  hashed_ = cells > static_cast<double>(kDenseCellsPerPoint * static_cast<std::int64_t>(finite) +
                                        kDenseCellsConstant);

  std::vector<std::int64_t> key_of(pts.size(), -1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    if (!p.allFinite())
      continue;
    std::int64_t c[3];
    for (int axis = 0; axis < 3; ++axis)
      c[axis] = division_.cellOf(p[axis] - origin_[axis], 0, dims_[axis] - 1);
    key_of[i] = cellKey(c[0], c[1], c[2]);
  }

  if (!hashed_) {
    // Counting sort of the points by cell.
    const auto n_cells = static_cast<std::size_t>(cells);
    cell_start_.assign(n_cells + 1, 0);
    for (const auto k : key_of)
      if (k >= 0)
        ++cell_start_[static_cast<std::size_t>(k) + 1];
    for (std::size_t c = 0; c < n_cells; ++c)
      cell_start_[c + 1] += cell_start_[c];
    sorted_.resize(finite);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (key_of[i] >= 0)
        sorted_[fill[static_cast<std::size_t>(key_of[i])]++] = static_cast<int>(i);
    if (keep_coordinates)
      gatherSortedPoints();
    return;
  }

  // Sparse occupancy: sort the point indices by key (stable: ties by index).
  sorted_.reserve(finite);
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (key_of[i] >= 0)
      sorted_.push_back(static_cast<int>(i));
  std::stable_sort(sorted_.begin(), sorted_.end(), [&](int a, int b) {
    return key_of[static_cast<std::size_t>(a)] < key_of[static_cast<std::size_t>(b)];
  });
  for (std::size_t s = 0; s < sorted_.size(); ++s) {
    const auto k = key_of[static_cast<std::size_t>(sorted_[s])];
    if (keys_.empty() || keys_.back() != k) {
      keys_.push_back(k);
      key_start_.push_back(static_cast<std::uint32_t>(s));
    }
  }
  key_start_.push_back(static_cast<std::uint32_t>(sorted_.size()));
  if (keep_coordinates)
    gatherSortedPoints();
}

void
UniformGrid::gatherSortedPoints()
{
  // A query scans whole runs of cells: with the coordinates in cell order it streams
  // through memory instead of jumping through the index to wherever each point lives.
  sorted_points_.resize(sorted_.size());
  for (std::size_t s = 0; s < sorted_.size(); ++s)
    sorted_points_[s] = (*pts_)[static_cast<std::size_t>(sorted_[s])];
}

template <typename Use>
auto
UniformGrid::withSortedPoints(Use&& use) const
{
  if (sorted_points_.size() == sorted_.size())
    return use([&](std::uint32_t s) -> const Eigen::Vector3d& { return sorted_points_[s]; });
  // no sorted copy: through the index
  return use([&](std::uint32_t s) -> const Eigen::Vector3d& {
    return (*pts_)[static_cast<std::size_t>(sorted_[s])];
  });
}

template <typename Visit>
void
UniformGrid::forEachRun(const Eigen::Vector3d& query, double radius, Visit&& visitRange) const
{
  if (dims_[0] == 0 || !query.allFinite() || !(radius >= 0.0))
    return;
  const double r2 = radius * radius;
  std::int64_t lo[3], hi[3];
  for (int axis = 0; axis < 3; ++axis) {
    // Cells -1 and dims stand for all those before and after the grid.
    const std::int64_t a = division_.cellOf(query[axis] - radius - origin_[axis], -1, dims_[axis]);
    const std::int64_t b = division_.cellOf(query[axis] + radius - origin_[axis], -1, dims_[axis]);
    if (b < 0 || a >= dims_[axis])
      return; // the ball misses the grid
    lo[axis] = std::max<std::int64_t>(a, 0);
    hi[axis] = std::min<std::int64_t>(b, dims_[axis] - 1);
  }
  const double rows = static_cast<double>(hi[1] - lo[1] + 1) * static_cast<double>(hi[2] - lo[2] + 1);
  if (hashed_ && rows > static_cast<double>(keys_.size())) {
    // A ball spanning more rows than there are occupied cells (a large radius over sparse
    // far-apart points, as when the k-nearest search grows its ball): scanning the rows
    // would cost up to the square of the grid's extent, so test the occupied cells
    // instead. Keys ascend in the same z, y, x order as the rows, so the order of the
    // results is the same.
    for (std::size_t c = 0; c < keys_.size(); ++c) {
      const std::int64_t key = keys_[c];
      const std::int64_t ix = key % dims_[0];
      const std::int64_t iy = (key / dims_[0]) % dims_[1];
      const std::int64_t iz = key / (dims_[0] * dims_[1]);
      if (ix >= lo[0] && ix <= hi[0] && iy >= lo[1] && iy <= hi[1] && iz >= lo[2] && iz <= hi[2])
        visitRange(key_start_[c], key_start_[c + 1], Row{ix, ix, iy, iz});
    }
    return;
  }
  // Squared distance from the query to the slab of cells [c, c+1) along one axis.
  const auto gap2 = [&](int axis, std::int64_t c) {
    const double q = query[axis] - origin_[axis];
    const double below = static_cast<double>(c) * division_.cell() - q;
    const double above = q - static_cast<double>(c + 1) * division_.cell();
    const double g = std::max({below, above, 0.0});
    return g * g;
  };
  const double qx = query[0] - origin_[0];
  // Every x-coordinate of a row below lies within radius of qx.
  const double margin = division_.marginFor(std::abs(qx) + radius);
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
    const double gz = gap2(2, z);
    if (gz > r2)
      continue;
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
      // Only the part of the row inside the ball: the cells a row of the cube around the
      // ball adds beyond it hold no point within the radius, and skipping them keeps the
      // results and their order while a query reads about half as many points.
      const double gyz = gz + gap2(1, y);
      if (gyz > r2)
        continue;
      const double half = std::sqrt(r2 - gyz);
      // x0 may pass hi and x1 fall below lo by one cell: the row then misses the ball.
      const std::int64_t x0 = division_.cellOf(qx - half, lo[0], hi[0] + 1, margin);
      const std::int64_t x1 = division_.cellOf(qx + half, lo[0] - 1, hi[0], margin);
      if (x0 > x1)
        continue;
      const auto range = rowRange(x0, x1, y, z);
      if (range.first < range.second)
        visitRange(range.first, range.second, Row{x0, x1, y, z});
    }
  }
}

std::pair<std::uint32_t, std::uint32_t>
UniformGrid::rowRange(std::int64_t x0, std::int64_t x1, std::int64_t y, std::int64_t z) const
{
  if (x0 > x1)
    return {0, 0};
  if (!hashed_)
    return {cell_start_[static_cast<std::size_t>(cellKey(x0, y, z))],
            cell_start_[static_cast<std::size_t>(cellKey(x1, y, z)) + 1]};
  // The cells of one x-row are consecutive keys: find the occupied ones by bisection.
  const auto first = std::lower_bound(keys_.begin(), keys_.end(), cellKey(x0, y, z));
  const auto last = std::upper_bound(first, keys_.end(), cellKey(x1, y, z));
  return {key_start_[static_cast<std::size_t>(first - keys_.begin())],
          key_start_[static_cast<std::size_t>(last - keys_.begin())]};
}

void
UniformGrid::visitCells(const Eigen::Vector3d& query,
                        double radius,
                        std::vector<int>& indices,
                        std::vector<double>& sqr_distances) const
{
  const double r2 = radius * radius;
  const auto scan = [&](auto&& point) {
    forEachRun(query, radius, [&](std::uint32_t begin, std::uint32_t end, const Row&) {
      for (std::uint32_t s = begin; s < end; ++s) {
        const double d2 = (point(s) - query).squaredNorm();
        if (d2 <= r2) {
          indices.push_back(sorted_[s]);
          sqr_distances.push_back(d2);
        }
      }
    });
  };
  withSortedPoints(scan);
}

void
UniformGrid::radiusRuns(const Eigen::Vector3d& query, double radius, std::vector<Run>& runs) const
{
  runs.clear();
  forEachRun(query, radius, [&](std::uint32_t begin, std::uint32_t end, const Row&) {
    if (!runs.empty() && runs.back()[1] == begin)
      runs.back()[1] = end; // adjacent rows of a small grid: one longer run
    else
      runs.push_back({begin, end});
  });
}

void
UniformGrid::radiusSearch(const Eigen::Vector3d& query,
                          double radius,
                          std::vector<int>& indices,
                          std::vector<double>& sqr_distances) const
{
  indices.clear();
  sqr_distances.clear();
  if (pts_)
    visitCells(query, radius, indices, sqr_distances);
}

std::size_t
UniformGrid::radiusCount(const Eigen::Vector3d& query, double radius) const
{
  if (!pts_)
    return 0;
  const double r2 = radius * radius;
  // A cell counts whole only when all of it lies well inside the ball: its faces pushed out
  // by slack (more than the rounding that put a point in its cell) and the ball shrunk by a
  // relative 1e-7 (more than the rounding of a point's squared distance), so that every
  // point of it is one radiusSearch() finds. The rest are tested one by one.
  const double magnitude = std::max({origin_.cwiseAbs().maxCoeff(), query.cwiseAbs().maxCoeff(),
                                     (origin_ + division_.cell() * Eigen::Vector3d(static_cast<double>(dims_[0]),
                                                                        static_cast<double>(dims_[1]),
                                                                        static_cast<double>(dims_[2])))
                                         .cwiseAbs()
                                         .maxCoeff()});
  const double slack = 1e-9 * division_.cell() + 16.0 * std::numeric_limits<double>::epsilon() * magnitude;
  const double inner = radius * (1.0 - 1e-7) - 2.0 * slack;
  // Squared distance from the query to the far face of the slab of cells [c, c+1).
  const auto far2 = [&](int axis, std::int64_t c) {
    const double q = query[axis] - origin_[axis];
    const double g = std::max(std::abs(q - (static_cast<double>(c) * division_.cell() - slack)),
                              std::abs(static_cast<double>(c + 1) * division_.cell() + slack - q));
    return g * g;
  };
  const auto count = [&](auto&& point) {
    std::size_t found = 0;
    const auto test = [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t s = begin; s < end; ++s)
        found += (point(s) - query).squaredNorm() <= r2 ? 1 : 0;
    };
    forEachRun(query, radius, [&](std::uint32_t begin, std::uint32_t end, const Row& row) {
      const double f = far2(1, row.y) + far2(2, row.z);
      if (!(inner > 0.0) || !(f < inner * inner)) {
        test(begin, end);
        return;
      }
      // The cells of the row whose x-extent (pushed out by slack) lies within the chord.
      const double half = std::sqrt(inner * inner - f);
      const double qx = query[0] - origin_[0];
      const std::int64_t i0 = std::max<std::int64_t>(
          row.x0, static_cast<std::int64_t>(std::ceil((qx - half + slack) / division_.cell())));
      const std::int64_t i1 = std::min<std::int64_t>(
          row.x1, static_cast<std::int64_t>(std::floor((qx + half - slack) / division_.cell())) - 1);
      if (i0 > i1) {
        test(begin, end);
        return;
      }
      const auto whole = rowRange(i0, i1, row.y, row.z);
      test(begin, whole.first);
      found += whole.second - whole.first;
      test(whole.second, end);
    });
    return found;
  };
  return withSortedPoints(count);
}

void
UniformGrid::nearestKSearch(const Eigen::Vector3d& query,
                            int k,
                            int skip,
                            std::vector<int>& indices,
                            std::vector<double>& sqr_distances) const
{
  indices.clear();
  sqr_distances.clear();
  if (!pts_)
    return;
  const Points& pts = *pts_;
  const std::size_t available = sorted_.size() - ((skip >= 0 && skip < static_cast<int>(pts.size()) &&
                                                   pts[static_cast<std::size_t>(skip)].allFinite())
                                                      ? 1
                                                      : 0);
  const std::size_t want = std::min<std::size_t>(k > 0 ? static_cast<std::size_t>(k) : 0, available);
  if (want == 0 || !query.allFinite())
    return;
  const double extent = std::max({dims_[0], dims_[1], dims_[2]}) * division_.cell();
  const double give_up = 2.0 * extent + (query - origin_).norm();
  // Grow the radius until the ball holds enough points: those within it then include the k
  // nearest.
  const auto growBall = [&](auto&& enough) {
    for (double radius = division_.cell();; radius *= 2.0)
      if (enough(radius) || radius > give_up)
        return;
  };
  if (want == 1) {
    // The nearest alone (a point-to-node map asks this of every input point): the least
    // (squared distance, index) pair of the same balls, kept on the fly instead of listed,
    // so the result is the one the general path below returns. Balls before the last held
    // no point, so the pair need not be reset between them.
    double best_d2 = std::numeric_limits<double>::infinity();
    int best_i = -1;
    withSortedPoints([&](auto&& point) {
      growBall([&](double radius) {
        const double r2 = radius * radius;
        forEachRun(query, radius, [&](std::uint32_t begin, std::uint32_t end, const Row&) {
          for (std::uint32_t s = begin; s < end; ++s) {
            const double d2 = (point(s) - query).squaredNorm();
            if (!(d2 <= r2))
              continue;
            const int i = sorted_[s];
            if (i != skip && (d2 < best_d2 || (d2 == best_d2 && i < best_i))) {
              best_d2 = d2;
              best_i = i;
            }
          }
        });
        return best_i >= 0;
      });
    });
    if (best_i >= 0) {
      indices.push_back(best_i);
      sqr_distances.push_back(best_d2);
    }
    return;
  }
  // Scratch kept per thread: the searches of a cloud's points would otherwise allocate
  // three lists each.
  thread_local std::vector<int> found;
  thread_local std::vector<double> d2;
  thread_local std::vector<std::pair<double, int>> best;
  growBall([&](double radius) {
    found.clear();
    d2.clear();
    visitCells(query, radius, found, d2);
    best.clear();
    for (std::size_t i = 0; i < found.size(); ++i)
      if (found[i] != skip)
        best.emplace_back(d2[i], found[i]);
    return best.size() >= want;
  });
  // Only the k nearest need an order (ties by index: pairs compare totally).
  const std::size_t keep = std::min(best.size(), want);
  std::partial_sort(best.begin(), best.begin() + static_cast<std::ptrdiff_t>(keep), best.end());
  best.resize(keep);
  for (const auto& b : best) {
    indices.push_back(b.second);
    sqr_distances.push_back(b.first);
  }
}

} // namespace l1skeleton
} // namespace pcl
