/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
// Organized clouds (width x height, as depth cameras give them) with NaN where the ray
// hit nothing: the NaN pixels are skipped, and the point map keeps the image layout.

#include "robustness/robustness_checks.h"

#include <pcl/console/print.h>

#include <cmath>
#include <limits>

using robust::Cloud;

namespace
{
constexpr int kWidth = 80;
constexpr int kHeight = 60;
constexpr double kCylinderRadius = 0.25;
constexpr double kDepth = 1.5;
constexpr double kHalfHeight = 0.8;

/** \brief Depth image of a pinhole camera at the origin looking down +z at a vertical
 *  cylinder (axis along y through (0, 0, depth), radius r, |y| <= half_height): each pixel
 *  is the first hit of its ray, or NaN when the ray misses; every holes-th pixel is a NaN
 *  hole as well (dropouts of the sensor). */
Cloud::Ptr
cylinderDepthImage(double r, double depth, double half_height, int holes)
{
  Cloud::Ptr image(new Cloud(kWidth, kHeight));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double focal = 0.8 * kWidth;
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u) {
      auto& p = image->at(u, v);
      p = pcl::PointXYZ(nan, nan, nan);
      if (holes > 0 && (v * kWidth + u) % holes == holes - 1)
        continue;
      // Ray t (a, b, 1): (t a)^2 + (t - depth)^2 = r^2, nearest root.
      const double a = (u - 0.5 * kWidth) / focal, b = (v - 0.5 * kHeight) / focal;
      const double qa = a * a + 1.0, qb = -2.0 * depth, qc = depth * depth - r * r;
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc < 0.0)
        continue;
      const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
      if (std::abs(t * b) > half_height)
        continue;
      p = pcl::PointXYZ(static_cast<float>(t * a), static_cast<float>(t * b), static_cast<float>(t));
    }
  image->is_dense = false;
  return image;
}
} // namespace

TEST(Organized, DepthImageOfACylinderWithHoles)
{
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  for (const int holes : {0, 7, 2}) {
    SCOPED_TRACE(holes);
    const auto image = cylinderDepthImage(kCylinderRadius, kDepth, kHalfHeight, holes);
    ASSERT_EQ(image->width, static_cast<std::uint32_t>(kWidth));
    ASSERT_EQ(image->height, static_cast<std::uint32_t>(kHeight));
    std::size_t finite = 0;
    for (const auto& p : *image)
      finite += std::isfinite(p.x);
    ASSERT_GT(finite, 500u) << "the cylinder should fill part of the image";
    ASSERT_LT(finite, image->size()) << "the background should be NaN";

    const auto run = robust::runChecked(image);
    if (!run.ok)
      continue;
    // One entry per pixel, row-major like the cloud; NaN pixels belong to no node.
    for (int v = 0; v < kHeight; ++v)
      for (int u = 0; u < kWidth; ++u) {
        if (!std::isfinite(image->at(u, v).x)) {
          EXPECT_EQ(run.skeleton.point_to_node[static_cast<std::size_t>(v * kWidth + u)], -1)
              << u << ", " << v;
        }
      }
    // The nodes lie within the box of the seen surface, grown by the radius.
    for (const auto& p : run.skeleton.nodes) {
      EXPECT_LE(std::abs(p.y), kHalfHeight + kCylinderRadius) << p;
      EXPECT_GE(p.z, kDepth - 2.0 * kCylinderRadius) << p;
      EXPECT_LE(p.z, kDepth + kCylinderRadius) << p;
      EXPECT_LE(std::abs(p.x), kCylinderRadius) << p;
    }
  }
}
