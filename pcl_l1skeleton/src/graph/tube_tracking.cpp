/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/graph/branch_walk.h>
#include <pcl_l1skeleton/graph/facing_ends.h>
#include <pcl_l1skeleton/graph/piece_joins.h>
#include <pcl_l1skeleton/graph/skeleton_topology.h>
#include <pcl_l1skeleton/graph/spanning_skeleton.h>
#include <pcl_l1skeleton/graph/tube_tracking.h>
#include <pcl_l1skeleton/recentering/recenter_skeleton.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace pcl
{
namespace l1skeleton
{
namespace
{
// A fitted centre farther than this many radii from where the walk predicted it belongs to
// something else than the tube being followed.
constexpr double kMaxCentreOffset = 0.75;
// A section whose radius differs from the tube's by more than this factor is another shape:
// a cap (smaller), a junction or a flat part (larger).
constexpr double kMaxRadiusFactor = 2.0;
// cos(30 degrees): the most a walk turns from one section to the next. A tube of radius r
// bent round a radius of 2 r turns by 29 degrees per step of one radius.
constexpr double kMinStepCos = 0.866;
// The reach of a walk's sections, in units of the fit's scale of 1.5 radii: 1.9 radii, the
// far wall from a guess three quarters of a radius off the axis, plus a margin.
constexpr double kWalkSearchRatio = 1.25;
// A walk stopped by a section that is not its tube's reached the node ahead of it (within
// 45 degrees) within this many radii: the stem of a T stops where its sections start to
// cut the bar, one radius short of the bar's surface, and the bar's nodes may lie off its
// axis by most of another (a thinly scanned corner of the 20K cube: 2.3 radii).
constexpr double kJunctionReach = 3.0;
const double kAheadCos = std::sqrt(0.5);
// A free end within this many tube radii, along its branch, of the node a walk reached is a
// hook the walk passed by.
constexpr double kHookFactor = 2.0;
// Most steps of a walk (of one radius each). A walk goes as far as its tube's sections do;
// this only bounds its cost.
constexpr std::size_t kMaxSteps = 64;
// A first section that the narrow window refuses is searched this much wider (re-centering's
// window, 2 scales): the end may lie on the tube's wall, and its local radius be half the
// tube's (a torus scanned ten times thinner on one side).
constexpr double kFirstSearchRatio = 2.0;
// Two walks' tips meet when they are within this many radii of each other (and their
// lines meet ahead of both): a corner of tubes of radius r leaves each walk about 1.5 r
// short of the other's axis.
constexpr double kMeetReach = 4.0;

// cos(75 degrees): two walks into one corner come along tubes that make at least this angle
// there (90 degrees at a cube's corner, 180 across a gap). Walks heading nearly the same way
// come from two limbs that diverge behind them, as the twigs of a fork.
constexpr double kMaxCornerCos = 0.259;

// Whether the lines from the tips of two walks along their directions meet ahead of both,
// within kMeetReach radii, closer than a radius, at a corner of at least 75 degrees between
// tubes of radii within a factor 2; meet is the point between them. Lines nearly parallel
// meet only when they face each other, side by side within a radius.
bool
linesMeet(const TubeTrack& x, const TubeTrack& y, double radius, Eigen::Vector3d& meet)
{
  const Eigen::Vector3d w = x.tip - y.tip;
  // The angle between the tubes from their branches' directions at the ends: at a corner the
  // last sections see both tubes, and the walks bend towards each other.
  if (x.start_direction.dot(y.start_direction) > kMaxCornerCos ||
      !(x.radius <= kMaxRadiusFactor * y.radius && y.radius <= kMaxRadiusFactor * x.radius))
    return false;
  const double b = x.direction.dot(y.direction);
  const double dx = x.direction.dot(w), dy = y.direction.dot(w);
  const double denominator = 1.0 - b * b;
  if (denominator < 1e-3) {
    // Parallel: facing each other (y ahead of x and x ahead of y), side by side.
    if (!(b < 0.0 && dx < 0.0))
      return false;
    const Eigen::Vector3d lateral = w - dx * x.direction;
    if (lateral.norm() > radius)
      return false;
    meet = 0.5 * (x.tip + y.tip);
    return true;
  }
  // The closest points x.tip + s x.direction and y.tip + t y.direction.
  const double s = (b * dy - dx) / denominator;
  const double t = (dy - b * dx) / denominator;
  const double slack = radius; // a tip may have stopped a little past the meeting point
  if (s < -slack || t < -slack || s > kMeetReach * radius || t > kMeetReach * radius)
    return false;
  const Eigen::Vector3d px = x.tip + s * x.direction, py = y.tip + t * y.direction;
  if ((px - py).norm() > radius)
    return false;
  meet = 0.5 * (px + py);
  return true;
}
} // namespace

TubeTrack
trackTube(const Graph& g,
          const std::vector<std::vector<int>>& adj,
          const NodeScales& scales,
          int a,
          const Points& points,
          const NeighborSearch& search,
          const InsideTest& inside,
          double min_scale,
          double loop_factor)
{
  TubeTrack track;
  const auto ua = static_cast<std::size_t>(a);
  if (adj[ua].size() != 1)
    return track;
  Eigen::Vector3d d = freeEndDirection(g, adj, a, holeScale(scales, ua));
  if (d.isZero())
    return track;
  track.start_direction = d;
  // The nodes behind the end: their radii give the tube's (the end's own sees the tip), and
  // those within the knot size are not what the walk runs into.
  const BranchWalk walk = walkBranch(g, adj, a, adj[ua][0]);
  const double knot = loop_factor * holeScale(scales, ua);
  std::vector<char> own(g.nodes.size(), 0);
  own[ua] = 1;
  for (std::size_t k = 0; k < walk.nodes.size(); ++k)
    if (walk.arc[k] <= knot)
      own[static_cast<std::size_t>(walk.nodes[k])] = 1;
  double r = tubeRadiusBehindEnd(walk, adj, scales.radius, scales.h[ua]);
  if (r == 0.0) // no node of degree 2 within h: the end's own radius
    r = scales.radius[ua];
  if (!(r > 0.0) || !std::isfinite(r))
    return track;
  double scale = sectionScale(min_scale, r);

  // The walk's guesses lie near the axis (within kMaxCentreOffset radii): a section need not
  // reach as far as re-centering's, whose nodes may be a radius off, and the less it holds
  // of a tube alongside, the fewer fits that tube spoils; the first section may need
  // re-centering's window. A thinly scanned stretch is fitted again in a slab twice as thick.
  const auto sectionOptions = [](bool first, bool thick) {
    RecenteringOptions o;
    o.search_ratio = first ? kFirstSearchRatio : kWalkSearchRatio;
    if (thick)
      o.slab_ratio *= 2.0;
    return o;
  };
  const RecenteringOptions first_thin = sectionOptions(true, false), first_thick = sectionOptions(true, true);
  const RecenteringOptions walk_thin = sectionOptions(false, false), walk_thick = sectionOptions(false, true);
  Eigen::Vector3d p = g.nodes[ua];
  // The nodes' local radius only estimates the tube's before re-centering (an off-centre
  // node is nearer one wall; on a one-sided scan of a thin tube it is a third of the tube's):
  // the first section fitted sets the radius the walk follows, and the end itself may be up
  // to that radius off the axis. So the first two steps also correct the direction, which
  // the end gave: the turn is tested from the third step on, between centres.
  double tube = 0.0;
  // The nearest node within `factor` tube radii of p (the larger of the walk's and the
  // node's), own branch near the end aside; with `ahead`, only nodes within 45 degrees of d.
  const auto nearestNode = [&](double factor, bool ahead, double& distance) {
    int nearest = -1;
    distance = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < g.nodes.size(); ++v) {
      if (own[v] || adj[v].empty())
        continue;
      const Eigen::Vector3d offset = g.nodes[v] - p;
      const double dist = offset.norm();
      if (dist <= factor * std::max(r, scales.radius[v]) && dist < distance &&
          (!ahead || offset.dot(d) >= kAheadCos * dist)) {
        distance = dist;
        nearest = static_cast<int>(v);
      }
    }
    return nearest;
  };
  double distance = 0.0;
  for (std::size_t steps = 0; steps < kMaxSteps; ++steps) {
    const Eigen::Vector3d guess = p + r * d;
    RecenteredNode section = recenterNode(guess, d, scale, points, search, walk_thin);
    if (!section.moved)
      section = recenterNode(guess, d, scale, points, search, walk_thick);
    if (!section.moved && !(tube > 0.0)) {
      section = recenterNode(guess, d, scale, points, search, first_thin);
      if (!section.moved)
        section = recenterNode(guess, d, scale, points, search, first_thick);
    }
    const Eigen::Vector3d step = section.position - p;
    const double length = step.norm();
    const bool accepted =
        section.moved &&
        (!(tube > 0.0) ||
         (section.radius * kMaxRadiusFactor >= tube && section.radius <= kMaxRadiusFactor * tube)) &&
        (section.position - guess).norm() <= (tube > 0.0 ? kMaxCentreOffset : 1.0) * section.radius &&
        length > 0.0 && (track.centres.size() < 2 || step.dot(d) >= kMinStepCos * length);
    if (!accepted) {
      // The section ahead is no longer this tube's alone: where it meets another tube (a
      // junction) the walk stops a few radii short of that tube's axis. The last leap must
      // stay in the shape: a section also fails where the data ends.
      track.reached = nearestNode(kJunctionReach, true, distance);
      if (track.reached >= 0 &&
          !inside.segmentInside(p, r, g.nodes[static_cast<std::size_t>(track.reached)],
                                scales.radius[static_cast<std::size_t>(track.reached)]))
        track.reached = -1;
      break;
    }
    if (!(tube > 0.0)) {
      tube = section.radius;
      r = tube;
      scale = sectionScale(min_scale, r);
    }
    d = step / length;
    p = section.position;
    track.centres.push_back(p);
    track.length += length;
    track.reached = nearestNode(1.0, false, distance);
    if (track.reached >= 0)
      break;
  }
  if (track.reached >= 0)
    track.length += distance;
  track.tip = p;
  track.direction = d;
  track.radius = r;
  return track;
}

int
joinEndsAlongTubes(Graph& g,
                   NodeScales& scales,
                   const Points& points,
                   const NeighborSearch& search,
                   const InsideTest& inside,
                   double min_scale,
                   double loop_factor)
{
  PieceJoins pieces(g);
  const std::vector<std::vector<int>>& adj = pieces.adjacency();
  std::vector<std::tuple<double, int, TubeTrack>> reaching; // walks that reached a node
  std::vector<std::pair<int, TubeTrack>> open;              // the other walks with a direction
  for (std::size_t a = 0; a < g.nodes.size(); ++a) {
    if (adj[a].size() != 1)
      continue;
    TubeTrack t =
        trackTube(g, adj, scales, static_cast<int>(a), points, search, inside, min_scale, loop_factor);
    if (t.reached >= 0)
      reaching.emplace_back(t.length, static_cast<int>(a), std::move(t));
    else if (!t.direction.isZero())
      open.emplace_back(static_cast<int>(a), std::move(t));
  }
  // A join from the free ends a and b through `walked` length of walks: both still free, and
  // within one piece the way round through the graph longer than a knot and than the walks.
  // closesHole's ratio to the straight edge guards against chords across a junction's knot;
  // a walk follows the tube, and a gap that spans a quarter of a ring is a hole all the same.
  const auto joinable = [&](int a, int b, bool b_free, double walked) {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (pieces.degree(a) != 1 || (b_free && pieces.degree(b) != 1))
      return false;
    const double knot = loop_factor * std::max(holeScale(scales, ua), holeScale(scales, ub));
    const double bound = std::max(knot, walked);
    return !pieces.samePiece(a, b) || boundedPathLength(g.nodes, adj, a, b, bound, false) > bound;
  };
  // The centres of end's walk as a chain of new nodes after it; returns the last one.
  const auto layChain = [&](int end, const Points& centres) {
    int from = end;
    for (const Eigen::Vector3d& c : centres) {
      const int v = pieces.addNode(g, c, end);
      scales.radius.push_back(inside.localRadius(c));
      scales.h.push_back(scales.h[static_cast<std::size_t>(end)]);
      pieces.join(g, from, v);
      from = v;
    }
    return from;
  };

  // Shortest first, ties by end: the same joins whatever the order of the walks.
  std::sort(reaching.begin(), reaching.end(), [](const auto& x, const auto& y) {
    return std::tie(std::get<0>(x), std::get<1>(x)) < std::tie(std::get<0>(y), std::get<1>(y));
  });
  int added = 0;
  std::vector<int> hooks; // free ends whose hook a walk passed by, to cut
  for (const auto& [length, a, t] : reaching) {
    if (!joinable(a, t.reached, false, length))
      continue;
    // A walk that reached a node next to a free end, rather than the end, passed by that end's
    // hook: the contraction bends a branch's last node off the axis (onto a thinly scanned
    // tube's wall), while the walk stays on it. The hook would be left as a spur.
    int hook = -1;
    for (const int u : adj[static_cast<std::size_t>(t.reached)]) {
      const BranchWalk stub = walkBranch(g, adj, t.reached, u, kHookFactor * t.radius);
      const int last = stub.nodes.back();
      if (stub.arc.back() <= kHookFactor * t.radius && pieces.degree(last) == 1 && last != a)
        hook = last;
    }
    // Within one piece, only a gap between two ends is closed (the walk reached the other end,
    // or its hook): a walk into the side of a branch of its own piece is a limb that rests on
    // another (a leaf's tip on the leaf below, in a scan of a maize plant), not a hole.
    if (pieces.samePiece(a, t.reached) && pieces.degree(t.reached) != 1 && hook < 0)
      continue;
    if (hook >= 0)
      hooks.push_back(hook);
    pieces.join(g, layChain(a, t.centres), t.reached);
    ++added;
  }

  // Walks that stopped where their lines meet: two branches that run into one corner (or one
  // gap) from either side, each stopped by the other's tube, with no node there to reach.
  std::vector<std::tuple<double, std::size_t, std::size_t, Eigen::Vector3d>> meetings;
  for (std::size_t i = 0; i < open.size(); ++i)
    for (std::size_t j = i + 1; j < open.size(); ++j) {
      const TubeTrack &ti = open[i].second, &tj = open[j].second;
      const double radius = std::max(ti.radius, tj.radius);
      const double apart = (ti.tip - tj.tip).norm();
      Eigen::Vector3d meet;
      if (apart <= kMeetReach * radius && linesMeet(ti, tj, radius, meet))
        meetings.emplace_back(apart, i, j, meet);
    }
  std::sort(meetings.begin(), meetings.end(), [](const auto& x, const auto& y) {
    return std::tie(std::get<0>(x), std::get<1>(x), std::get<2>(x)) <
           std::tie(std::get<0>(y), std::get<1>(y), std::get<2>(y));
  });
  for (const auto& [apart, i, j, meet] : meetings) {
    const auto& [a, ta] = open[i];
    const auto& [b, tb] = open[j];
    if (!joinable(a, b, true, ta.length + tb.length + apart))
      continue;
    const int last_b = layChain(b, tb.centres);
    // The point where the lines meet, unless it is next to a tip: it would add a kink only.
    Points centres = ta.centres;
    const double r = std::max(ta.radius, tb.radius);
    if ((meet - ta.tip).norm() > 0.5 * r && (meet - tb.tip).norm() > 0.5 * r)
      centres.push_back(meet);
    pieces.join(g, layChain(a, centres), last_b);
    ++added;
  }
  // The hooks go back to the node the walk reached, as long as they still end free.
  const std::vector<std::vector<int>> final_adj = pieces.adjacency();
  std::vector<char> cut(g.nodes.size(), 0);
  for (const int e : hooks) {
    if (final_adj[static_cast<std::size_t>(e)].size() != 1)
      continue;
    const BranchWalk stub = walkBranch(g, final_adj, e, final_adj[static_cast<std::size_t>(e)][0]);
    cut[static_cast<std::size_t>(e)] = 1;
    for (std::size_t k = 0; k + 1 < stub.nodes.size(); ++k)
      cut[static_cast<std::size_t>(stub.nodes[k])] = 1;
  }
  const auto onHook = [&](const Edge& e) {
    return cut[static_cast<std::size_t>(e[0])] || cut[static_cast<std::size_t>(e[1])];
  };
  g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(), onHook), g.edges.end());
  normalizeEdges(g);
  return added;
}

} // namespace l1skeleton
} // namespace pcl
