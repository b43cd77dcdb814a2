/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * runInChild: the text comes back whole, each run has its own memory peak, and failures,
 * exceptions and signals are reported.
 */
#include <pcl_l1skeleton/evaluation/report_child.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using pcl::l1skeleton::evaluation::ChildRun;
using pcl::l1skeleton::evaluation::runInChild;

namespace
{
/** Allocates and touches mib MiB, so that every page is resident. */
bool
touch(std::size_t mib, std::string& output)
{
  std::vector<char> block(mib << 20);
  for (std::size_t i = 0; i < block.size(); i += 4096)
    block[i] = static_cast<char>(i);
  // Read back so that the writes cannot be optimised away.
  long sum = 0;
  for (std::size_t i = 0; i < block.size(); i += 4096)
    sum += block[i];
  output = std::to_string(sum);
  return true;
}
} // namespace

TEST(RunInChild, PassesTheTextBackWhole)
{
  // Several times the pipe's buffer, with every byte value, so that a short read, a lost
  // chunk or a stop at a zero byte would show.
  std::string expected;
  for (int i = 0; i < 1 << 20; ++i)
    expected += static_cast<char>(i * 7 + i / 256);
  ChildRun run;
  std::string error;
  ASSERT_TRUE(runInChild(
      [&expected](std::string& out) {
        out = expected;
        return true;
      },
      run, error))
      << error;
  EXPECT_TRUE(error.empty());
  EXPECT_EQ(run.output.size(), expected.size());
  EXPECT_TRUE(run.output == expected);
}

TEST(RunInChild, EachRunHasItsOwnPeak)
{
  ChildRun small, big, after;
  std::string error, out;
  ASSERT_TRUE(runInChild([](std::string& o) { return touch(1, o); }, small, error)) << error;
  ASSERT_TRUE(runInChild([](std::string& o) { return touch(200, o); }, big, error)) << error;
  ASSERT_TRUE(runInChild([](std::string& o) { return touch(1, o); }, after, error)) << error;
  EXPECT_GT(small.peak_rss_mib, 0.0);
  // The 200 MiB are all resident at once in the big run, and in it alone.
  EXPECT_GE(big.peak_rss_mib - small.peak_rss_mib, 190.0);
  EXPECT_LT(big.peak_rss_mib - small.peak_rss_mib, 230.0);
  EXPECT_LT(after.peak_rss_mib, small.peak_rss_mib + 20.0)
      << "a later run must not inherit the peak of an earlier one";
}

TEST(RunInChild, MeasuresWallTime)
{
  ChildRun run;
  std::string error;
  ASSERT_TRUE(runInChild(
      [](std::string&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        return true;
      },
      run, error));
  EXPECT_GE(run.wall_seconds, 0.2);
  EXPECT_LT(run.wall_seconds, 5.0);
}

TEST(RunInChild, ReportsFailureExceptionAndSignal)
{
  ChildRun run;
  std::string error;
  EXPECT_FALSE(runInChild(
      [](std::string& out) {
        out = "the scan is empty";
        return false;
      },
      run, error));
  EXPECT_NE(error.find("the scan is empty"), std::string::npos) << error;
  EXPECT_EQ(run.output, "the scan is empty");

  EXPECT_FALSE(runInChild([](std::string&) -> bool { throw std::runtime_error("bad input"); },
                          run, error));
  EXPECT_NE(error.find("exception: bad input"), std::string::npos) << error;

  EXPECT_FALSE(runInChild(
      [](std::string&) -> bool {
        std::raise(SIGKILL);
        return true;
      },
      run, error));
  EXPECT_NE(error.find("signal " + std::to_string(SIGKILL)), std::string::npos) << error;

  // The parent goes on as before after all of them.
  EXPECT_TRUE(runInChild([](std::string&) { return true; }, run, error)) << error;
}
