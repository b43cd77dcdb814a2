/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/common/linked_components.h>
#include <pcl_l1skeleton/common/union_find.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// Cell coordinates stay below this, so that they never overflow; a cloud spread over more
// cells than that (a link tiny against its extent) gets larger cells, which are then not
// all within link across and have their points compared too.
constexpr double kMaxCellsPerAxis = 1073741824.0; // 2^30

using CellKey = std::array<std::int64_t, 3>;

/** Disjoint sets whose representative is the smallest member: a union hangs the larger
 *  root under the smaller, so a root is always its set's minimum. */
class SmallestRootSets
{
public:
  explicit SmallestRootSets(std::size_t n) : parent_(n)
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int
  find(int a)
  {
    return unionFindRoot(parent_, a);
  }

  void
  unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }

private:
  std::vector<int> parent_;
};

struct Cell
{
  CellKey key;
  std::size_t begin, end; // its points: order[begin, end)
};
} // namespace

std::vector<int>
linkedComponents(const Points& points, double link)
{
  const std::size_t n = points.size();
  SmallestRootSets sets(n);
  std::vector<int> label(n);
  std::iota(label.begin(), label.end(), 0);
  if (!(link > 0.0) || !std::isfinite(link))
    return label;

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(std::numeric_limits<double>::lowest());
  std::vector<int> order;
  order.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (points[i].allFinite()) {
      lo = lo.cwiseMin(points[i]);
      hi = hi.cwiseMax(points[i]);
      order.push_back(static_cast<int>(i));
    }
  if (order.empty())
    return label;
  // Half a link: a cell is sqrt(3)/2 link across, so all its points are linked.
  double cell = 0.5 * link;
  const double extent = (hi - lo).maxCoeff();
  if (extent / cell > kMaxCellsPerAxis)
    cell = extent / kMaxCellsPerAxis;
  const bool cells_are_linked = std::sqrt(3.0) * cell <= link;
  const auto reach = static_cast<std::int64_t>(std::ceil(link / cell)); // 2, or 1 for larger cells
  const double link2 = link * link;

  std::vector<CellKey> key_of(n);
  for (const int i : order)
    for (int axis = 0; axis < 3; ++axis)
      key_of[static_cast<std::size_t>(i)][static_cast<std::size_t>(axis)] = static_cast<std::int64_t>(
          std::min(kMaxCellsPerAxis, std::floor((points[static_cast<std::size_t>(i)][axis] - lo[axis]) / cell)));
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const CellKey& ka = key_of[static_cast<std::size_t>(a)];
    const CellKey& kb = key_of[static_cast<std::size_t>(b)];
    return ka != kb ? ka < kb : a < b;
  });
  std::vector<Cell> cells;
  for (std::size_t s = 0; s < order.size(); ++s) {
    const CellKey& k = key_of[static_cast<std::size_t>(order[s])];
    if (cells.empty() || cells.back().key != k)
      cells.push_back({k, s, s});
    cells.back().end = s + 1;
  }

  const auto near = [&](int a, int b) {
    return (points[static_cast<std::size_t>(a)] - points[static_cast<std::size_t>(b)]).squaredNorm() <= link2;
  };
  // Links between the points of two cells (or of one cell, a == b, when cells are larger).
  const auto linkCells = [&](const Cell& a, const Cell& b) {
    const bool same = &a == &b;
    if (cells_are_linked) {
      // One link joins the two components; further ones add nothing.
      if (sets.find(order[a.begin]) == sets.find(order[b.begin]))
        return;
      for (std::size_t s = a.begin; s < a.end; ++s)
        for (std::size_t t = b.begin; t < b.end; ++t)
          if (near(order[s], order[t])) {
            sets.unite(order[s], order[t]);
            return;
          }
      return;
    }
    for (std::size_t s = a.begin; s < a.end; ++s)
      for (std::size_t t = same ? s + 1 : b.begin; t < b.end; ++t)
        if (sets.find(order[s]) != sets.find(order[t]) && near(order[s], order[t]))
          sets.unite(order[s], order[t]);
  };

  // The offsets to the cells after a cell (in key order) that a link can reach: visiting
  // only those compares each pair of cells once.
  std::vector<CellKey> offsets;
  for (std::int64_t dx = -reach; dx <= reach; ++dx)
    for (std::int64_t dy = -reach; dy <= reach; ++dy)
      for (std::int64_t dz = -reach; dz <= reach; ++dz) {
        const CellKey offset = {dx, dy, dz};
        if (offset <= CellKey{0, 0, 0})
          continue;
        // The closest the two cells come, axis by axis.
        double gap2 = 0.0;
        for (const std::int64_t d : offset) {
          const double g = static_cast<double>(std::max<std::int64_t>(0, std::abs(d) - 1)) * cell;
          gap2 += g * g;
        }
        if (gap2 <= link2)
          offsets.push_back(offset);
      }

  for (const Cell& a : cells) {
    if (cells_are_linked)
      for (std::size_t s = a.begin + 1; s < a.end; ++s)
        sets.unite(order[a.begin], order[s]);
    else
      linkCells(a, a);
    for (const CellKey& d : offsets) {
      const CellKey k = {a.key[0] + d[0], a.key[1] + d[1], a.key[2] + d[2]};
      const auto b = std::lower_bound(cells.begin(), cells.end(), k,
                                      [](const Cell& c, const CellKey& key) { return c.key < key; });
      if (b != cells.end() && b->key == k)
        linkCells(a, *b);
    }
  }
  for (const int i : order)
    label[static_cast<std::size_t>(i)] = sets.find(i);
  return label;
}

} // namespace l1skeleton
} // namespace pcl
