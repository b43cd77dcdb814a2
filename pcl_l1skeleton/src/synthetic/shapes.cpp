/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/synthetic/shapes.h>

#include "centerline_builder.h"

#include <cmath>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

struct NamedShape
{
  Shape shape;
  const char* name;
};

constexpr NamedShape kShapes[] = {{Shape::Torus, "torus"},
                                  {Shape::Helix, "helix"},
                                  {Shape::Y, "y"},
                                  {Shape::Figure, "figure"},
                                  {Shape::Star, "star"},
                                  {Shape::Ladder, "ladder"},
                                  {Shape::CubeWireframe, "cube"},
                                  {Shape::Tree, "tree"}};

/** \brief Unit vector of the xz-plane at the given angle from +z, positive towards +x. */
Eigen::Vector3d
inXZ(double degrees)
{
  const double a = degrees * kPi / 180.0;
  return {std::sin(a), 0.0, std::cos(a)};
}
} // namespace

std::vector<Shape>
allShapes()
{
  std::vector<Shape> shapes;
  for (const NamedShape& s : kShapes)
    shapes.push_back(s.shape);
  return shapes;
}

std::string
shapeName(Shape shape)
{
  for (const NamedShape& s : kShapes)
    if (s.shape == shape)
      return s.name;
  return "unknown";
}

bool
shapeFromName(const std::string& name, Shape& shape)
{
  for (const NamedShape& s : kShapes) {
    if (name == s.name) {
      shape = s.shape;
      return true;
    }
  }
  return false;
}

Centerline
makeTorus(int segments)
{
  detail::CenterlineBuilder builder;
  if (segments < 3)
    return builder.take();
  const double major = 1.0, tube = 0.2;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * kPi * i / segments;
    builder.node({major * std::cos(a), major * std::sin(a), 0.0}, tube);
  }
  for (int i = 0; i < segments; ++i)
    builder.edge(i, (i + 1) % segments);
  return builder.take();
}

Centerline
makeHelix()
{
  detail::CenterlineBuilder builder;
  const double radius = 0.5, pitch = 0.5, tube = 0.1;
  const int turns = 3, per_turn = 64;
  const int segments = turns * per_turn;
  // Centred on the origin: z from -0.75 to 0.75.
  int previous = -1;
  for (int i = 0; i <= segments; ++i) {
    const double a = 2.0 * kPi * i / per_turn;
    const Eigen::Vector3d p(radius * std::cos(a),
                            radius * std::sin(a),
                            pitch * (static_cast<double>(i) / per_turn - 0.5 * turns));
    const int current = builder.node(p, tube);
    if (previous >= 0)
      builder.edge(previous, current);
    previous = current;
  }
  return builder.take();
}

Centerline
makeY()
{
  detail::CenterlineBuilder builder;
  const double tube = 0.1;
  const int joint = builder.node(Eigen::Vector3d::Zero(), tube);
  builder.extend(joint, Eigen::Vector3d(0.0, 0.0, -1.0), tube);
  builder.extend(joint, 0.8 * inXZ(-35.0), tube);
  builder.extend(joint, 0.55 * inXZ(35.0), tube);
  return builder.take();
}

Centerline
makeFigure()
{
  detail::CenterlineBuilder builder;
  // Body on the z axis, thickest at the waist; the half ball above the chest ends at 0.82.
  const int hips = builder.node({0.0, 0.0, 0.0}, 0.22);
  const int waist = builder.extend(hips, {0.0, 0.0, 0.32}, 0.25);
  const int chest = builder.extend(waist, {0.0, 0.0, 0.62}, 0.2);
  // A thin neck that shows above the body, then the head: a short thick segment.
  const int neck = builder.extend(chest, {0.0, 0.0, 0.95}, 0.065);
  const int head = builder.extend(neck, {0.0, 0.0, 1.08}, 0.13);
  builder.extend(head, {0.0, 0.0, 1.2}, 0.1);
  for (const double side : {-1.0, 1.0}) {
    // Arm: the shoulder joint sits inside the body, the arm goes outwards and down.
    const int shoulder = builder.extend(chest, {side * 0.24, 0.0, 0.62}, 0.085);
    const int elbow = builder.extend(shoulder, {side * 0.56, 0.0, 0.45}, 0.07);
    builder.extend(elbow, {side * 0.9, 0.0, 0.22}, 0.06);
    // Leg: far enough from the other one that the two tubes never touch.
    const int hip = builder.extend(hips, {side * 0.15, 0.0, -0.12}, 0.1);
    const int knee = builder.extend(hip, {side * 0.19, 0.0, -0.58}, 0.08);
    builder.extend(knee, {side * 0.21, 0.0, -1.05}, 0.065);
  }
  return builder.take();
}

Centerline
makeStar(int arms)
{
  detail::CenterlineBuilder builder;
  if (arms < 3)
    return builder.take();
  const double tube = 0.08, length = 1.0;
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  const int centre = builder.node(Eigen::Vector3d::Zero(), tube);
  for (int i = 0; i < arms; ++i) {
    // Fibonacci lattice: equal-area bands in z, golden-angle steps in azimuth.
    const double z = 1.0 - (2.0 * i + 1.0) / arms;
    const double rho = std::sqrt(1.0 - z * z);
    const double a = golden_angle * i;
    builder.extend(centre, length * Eigen::Vector3d(rho * std::cos(a), rho * std::sin(a), z), tube);
  }
  return builder.take();
}

Centerline
makeLadder()
{
  detail::CenterlineBuilder builder;
  const double tube = 0.05;
  const double xs[] = {-0.8, -0.6, 0.0, 0.6, 0.8}; // rod ends and the three rungs
  int rod[2][5];
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? -0.25 : 0.25;
    for (int i = 0; i < 5; ++i) {
      rod[side][i] = builder.node({xs[i], y, 0.0}, tube);
      if (i > 0)
        builder.edge(rod[side][i - 1], rod[side][i]);
    }
  }
  for (int i = 1; i <= 3; ++i)
    builder.edge(rod[0][i], rod[1][i]);
  return builder.take();
}

Centerline
makeCubeWireframe()
{
  detail::CenterlineBuilder builder;
  const double tube = 0.05;
  // Corner i has coordinate k equal to +0.5 when bit k of i is set.
  for (int i = 0; i < 8; ++i)
    builder.node({(i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5}, tube);
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(i & bit))
        builder.edge(i, i | bit);
  return builder.take();
}

Centerline
makeShape(Shape shape, std::uint64_t seed)
{
  switch (shape) {
  case Shape::Torus:
    return makeTorus();
  case Shape::Helix:
    return makeHelix();
  case Shape::Y:
    return makeY();
  case Shape::Figure:
    return makeFigure();
  case Shape::Star:
    return makeStar();
  case Shape::Ladder:
    return makeLadder();
  case Shape::CubeWireframe:
    return makeCubeWireframe();
  case Shape::Tree:
    return makeTree(seed);
  }
  return Centerline();
}

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
