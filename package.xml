<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pcl_l1skeleton</name>
  <version>0.1.0</version>
  <description>
    Curve skeleton of raw, unoriented, noisy and incomplete 3D point clouds by the
    L1-medial skeleton method (Huang et al., SIGGRAPH 2013), as a PCL-style C++ library
    (pcl::L1MedialSkeleton) with point cloud I/O, synthetic scans and command-line tools.
  </description>
  <maintainer email="maintainers@pcl-l1skeleton.invalid">pcl_l1skeleton maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>libpcl-all-dev</depend>
  <depend>eigen</depend>
  <depend>boost</depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
