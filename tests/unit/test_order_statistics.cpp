/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 *
 * upperMedian against values whose order is known: the middle one of an odd count, the
 * upper middle one of an even count, whatever the input order, and the given value for none.
 */
#include <pcl_l1skeleton/common/order_statistics.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace
{
using pcl::l1skeleton::upperMedian;

TEST(UpperMedian, TheMiddleOfAnOddCountAndTheUpperMiddleOfAnEvenOne)
{
  EXPECT_DOUBLE_EQ(upperMedian(std::vector<double>{5.0, 1.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(upperMedian(std::vector<double>{4.0, 1.0, 3.0, 2.0}), 3.0);
  EXPECT_DOUBLE_EQ(upperMedian(std::vector<double>{7.0}), 7.0);
  EXPECT_EQ(upperMedian(std::vector<std::size_t>{10, 40, 20, 30, 50, 60}), 40u);
}

TEST(UpperMedian, TheGivenValueForNone)
{
  EXPECT_DOUBLE_EQ(upperMedian(std::vector<double>{}), 0.0);
  EXPECT_DOUBLE_EQ(upperMedian(std::vector<double>{}, 1.0), 1.0);
}

TEST(UpperMedian, LeavesTheCallersValuesAlone)
{
  const std::vector<double> values{3.0, 2.0, 1.0};
  EXPECT_DOUBLE_EQ(upperMedian(values), 2.0);
  EXPECT_EQ(values, (std::vector<double>{3.0, 2.0, 1.0}));
}

} // namespace
