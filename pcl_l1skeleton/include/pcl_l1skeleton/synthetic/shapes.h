/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <pcl_l1skeleton/synthetic/centerline.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace synthetic
{
/** \brief The synthetic shapes, each with a known centerline; sizes are about 1. */
enum class Shape
{
  Torus,         //!< one loop
  Helix,         //!< one open curve, three turns
  Y,             //!< one junction, three arms of different lengths
  Figure,        //!< a thick body with thin limbs and a head
  Star,          //!< eight straight arms from one junction
  Ladder,        //!< two rods and three rungs: two loops
  CubeWireframe, //!< the twelve edges of a cube: five loops
  Tree           //!< a branching plant: trunk and three levels of branches, from a seed
};

/** \brief All shapes, in the order of the enum. */
std::vector<Shape>
allShapes();

/** \brief The name of a shape: torus, helix, y, figure, star, ladder, cube, tree. */
std::string
shapeName(Shape shape);

/** \brief The shape of a name given by shapeName (lower case, exact).
 * \param[in] name the name
 * \param[out] shape the shape, when true is returned
 * \return false for an unknown name */
bool
shapeFromName(const std::string& name, Shape& shape);

/** \brief Torus in the xy-plane: major radius 1, tube radius 0.2, a closed polyline of
 *  segments straight segments.
 * \param[in] segments number of segments (fewer than 3 gives an empty centerline) */
Centerline
makeTorus(int segments = 128);

/** \brief Helix of three turns around the z axis: radius 0.5, pitch 0.5, tube radius 0.1,
 *  64 segments per turn. */
Centerline
makeHelix();

/** \brief Y in the xz-plane: a stem of length 1 downwards and two arms of lengths 0.8 and
 *  0.55 at 35 degrees from the vertical, tube radius 0.1: one junction, three ends. */
Centerline
makeY();

/** \brief A standing figure, about 2.4 tall: a body of radius 0.2 to 0.25, arms and legs of
 *  radius 0.1 down to 0.06, a neck of radius 0.065 and a head of radius 0.13. Two junctions
 *  (hips of degree 3, chest of degree 4: body, neck, two arms), five ends. */
Centerline
makeFigure();

/** \brief Straight arms of length 1 and tube radius 0.08 from one junction at the origin,
 *  along directions spread evenly over the sphere (Fibonacci lattice).
 * \param[in] arms number of arms (fewer than 3 gives an empty centerline) */
Centerline
makeStar(int arms = 8);

/** \brief Ladder in the xy-plane: two rods of length 1.6, 0.5 apart, joined by three rungs
 *  0.6 apart, tube radius 0.05: two loops, six junctions, four ends. */
Centerline
makeLadder();

/** \brief Wireframe of the cube [-0.5, 0.5]^3, tube radius 0.05: eight junctions of
 *  degree 3, five loops. */
Centerline
makeCubeWireframe();

/** \brief A plant: a trunk of height 1 and radius 0.08 to 0.06 carrying three levels of
 *  branches (4 branches, 2-3 sub-branches each, 1-2 twigs each) whose radii decrease per level
 *  down to twigs of radius 0.03. The directions, lengths and
 *  branching points are drawn from the seed; a candidate branch that would come closer to
 *  another one than their radii (plus a margin) away from their common joints is drawn again
 *  or left out, so branches meet only at their joints.
 * \param[in] seed the seed (the same seed gives the same tree on every platform) */
Centerline
makeTree(std::uint64_t seed = 0);

/** \brief The centerline of a shape.
 * \param[in] shape the shape
 * \param[in] seed used by the shapes drawn at random (Tree); ignored by the others */
Centerline
makeShape(Shape shape, std::uint64_t seed = 0);

} // namespace synthetic
} // namespace l1skeleton
} // namespace pcl
