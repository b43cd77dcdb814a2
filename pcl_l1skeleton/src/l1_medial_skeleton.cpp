/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * Explicit instantiations for the common point types, so users do not compile the
 * templates. Other point types: define PCL_L1SKELETON_NO_PRECOMPILE (or PCL_NO_PRECOMPILE)
 * before including <pcl_l1skeleton/l1_medial_skeleton.h>.
 */
#include <pcl_l1skeleton/impl/l1_medial_skeleton.hpp>

#include <pcl/point_types.h>

template class pcl::L1MedialSkeleton<pcl::PointXYZ>;
template class pcl::L1MedialSkeleton<pcl::PointXYZI>;
template class pcl::L1MedialSkeleton<pcl::PointXYZRGB>;
template class pcl::L1MedialSkeleton<pcl::PointXYZRGBA>;
template class pcl::L1MedialSkeleton<pcl::PointNormal>;
template class pcl::L1MedialSkeleton<pcl::PointXYZRGBNormal>;
