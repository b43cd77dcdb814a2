/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * pcl_l1_skeleton refuses bad command lines, parameters, inputs and outputs: the documented
 * exit code, a message on stderr, no output file, the input untouched.
 */
#include "cli/cli_test_utils.h"

#include <pcl_l1skeleton/io/cloud_io.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

using namespace cli_test;
using pcl::l1skeleton::io::writePointCloud;

namespace
{
constexpr int kFailure = 1;
constexpr int kUsage = 2;

class CliErrors : public ::testing::Test
{
protected:
  void
  SetUp() override
  {
    folder_ = freshFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
    input_ = folder_ + "/y.xyz";
    std::string error;
    ASSERT_TRUE(writePointCloud(input_, yScan(300, 11), error)) << error;
  }

  /** Run the tool and check the refusal: exit code, a message on stderr containing
   *  message_part, nothing on stdout, no output file, the inputs' bytes unchanged, and no
   *  file left behind in the folder besides those that were there. */
  void
  expectRefused(const std::vector<std::string>& args,
                int exit_code,
                const std::string& message_part,
                const std::string& output,
                const std::vector<std::string>& inputs)
  {
    std::vector<std::string> before;
    for (const std::string& file : inputs)
      before.push_back(readBytes(file));
    const bool output_existed = fs::exists(output);
    const std::size_t files_before = filesInFolder();

    const ToolRun run = runTool(args, folder_, "run" + std::to_string(runs_++));
    EXPECT_EQ(run.exit_code, exit_code) << run.err;
    EXPECT_NE(run.err.find(message_part), std::string::npos)
        << "stderr does not contain '" << message_part << "':\n"
        << run.err;
    EXPECT_NE(run.err.find("pcl_l1_skeleton: "), std::string::npos) << run.err;
    EXPECT_EQ(run.out, "");
    if (exit_code == kUsage) {
      EXPECT_NE(run.err.find("--help"), std::string::npos) << "no usage hint: " << run.err;
    }
    if (!output_existed) {
      EXPECT_FALSE(fs::exists(output)) << output;
    }
    for (std::size_t i = 0; i < inputs.size(); ++i)
      EXPECT_EQ(readBytes(inputs[i]), before[i]) << inputs[i] << " changed";
    // The two capture files of the run are the only new files.
    EXPECT_EQ(filesInFolder(), files_before + 2);
  }

  std::size_t
  filesInFolder() const
  {
    std::size_t count = 0;
    for (const auto& entry : fs::recursive_directory_iterator(folder_))
      count += entry.is_directory() ? 0 : 1;
    return count;
  }

  std::string folder_;
  std::string input_;
  int runs_ = 0;
};

} // namespace

TEST_F(CliErrors, BadCommandLinesExitWithTwoAndNameTheOption)
{
  const std::string out = folder_ + "/out.ply";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "expected INPUT and OUTPUT"},
      {{input_}, "expected INPUT and OUTPUT"},
      {{input_, out, folder_ + "/third.ply"}, "expected INPUT and OUTPUT"},
      {{input_, out, "--bogus"}, "'--bogus'"},
      {{input_, out, "-x"}, "'-x'"},
      {{input_, out, "--mu"}, "--mu needs a value"},
      {{input_, out, "--mu", "abc"}, "--mu"},
      {{input_, out, "--mu", "0.3x"}, "--mu"},
      {{input_, out, "--mu", " 0.3"}, "--mu"},
      {{input_, out, "--mu", ""}, "--mu"},
      {{input_, out, "--mu=nan"}, "--mu"},
      {{input_, out, "--h0", "inf"}, "--h0"},
      {{input_, out, "--growth", "1e999"}, "--growth"},
      {{input_, out, "--samples", "5.5"}, "--samples"},
      {{input_, out, "--samples", "99999999999"}, "--samples"},
      {{input_, out, "--sigma-k", "+-3"}, "--sigma-k"},
      {{input_, out, "--seed", "-1"}, "--seed"},
      {{input_, out, "--seed", "1.5"}, "--seed"},
      {{input_, out, "--attraction", "median"}, "--attraction"},
      {{input_, out, "--quiet=yes"}, "--quiet takes no value"},
      {{input_, out, "--threads"}, "--threads needs a value"},
  };
  for (const auto& [args, message] : cases) {
    std::string shown;
    for (const std::string& a : args)
      shown += "[" + a + "] ";
    SCOPED_TRACE(shown);
    expectRefused(args, kUsage, message, out, {input_});
  }
}

TEST_F(CliErrors, InvalidParametersExitWithTwoAndNameTheParameter)
{
  const std::string out = folder_ + "/out.ply";
  // Each value is out of its parameter's range; the message names the parameter and the
  // value it got.
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"--mu", "0.7", "mu must be"},
      {"--mu", "-0.1", "mu must be"},
      {"--h0", "-1", "initial radius h0"},
      {"--h0-factor", "0", "initial radius factor"},
      {"--growth", "0", "radius growth ratio"},
      {"--min-relative-growth", "-0.1", "minimum relative radius growth"},
      {"--density-radius", "-2", "density radius ratio"},
      {"--sigma-k", "0", "sigma smoothing K"},
      {"--branch-threshold", "0.2", "branch threshold"},
      {"--tracing-cosine", "0.5", "tracing cosine"},
      {"--min-branch-size", "1", "minimum branch size"},
      {"--samples", "-5", "sample count"},
      {"--sample-ratio", "0", "sample ratio"},
      {"--sample-ratio", "1.5", "sample ratio"},
      {"--min-samples", "0", "minimum sample count"},
      {"--max-iterations", "0", "iterations per stage"},
      {"--tolerance", "-1", "convergence tolerance"},
      {"--max-stages", "0", "maximum number of stages"},
      {"--threads", "-1", "thread count"},
  };
  for (const auto& [option, value, name] : cases) {
    SCOPED_TRACE(option + " " + value);
    expectRefused({input_, out, option, value}, kUsage, name, out, {input_});
    const std::string err = readBytes(folder_ + "/run" + std::to_string(runs_ - 1) + ".stderr");
    EXPECT_NE(err.find("invalid parameter: "), std::string::npos) << err;
    EXPECT_NE(err.find("got " + value), std::string::npos) << err;
  }
}

TEST_F(CliErrors, MissingFolderMalformedOrEmptyInputsExitWithOne)
{
  const std::string out = folder_ + "/out.ply";
  expectRefused({folder_ + "/missing.xyz", out}, kFailure, "missing.xyz", out, {});
  expectRefused({folder_, out}, kFailure, "folder", out, {});

  const std::vector<std::pair<std::string, std::string>> bad_files = {
      {"truncated.ply", "ply\nformat ascii 1.0\nelement vertex 10\nproperty float x\n"
                        "property float y\nproperty float z\nend_header\n1 2 3\n4 5 6\n"},
      {"garbage.pcd", "this is not a point cloud\n"},
      {"bad_line.xyz", "1 2 3\n4 5 6\n7 eight 9\n"},
      {"binary_junk.csv", std::string("\x01\x02\x03\xff,\x00,z\n", 9)},
      {"cloud.stl", "solid nothing\nendsolid\n"},
      {"empty.xyz", ""},
      {"only_comments.txt", "# x y z\n\n# nothing\n"},
      {"no_vertex.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                        "property float y\nproperty float z\nend_header\n"},
      {"empty.pcd", "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                    "COUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\n"
                    "DATA ascii\n"},
  };
  for (const auto& [name, bytes] : bad_files) {
    SCOPED_TRACE(name);
    const std::string path = folder_ + "/" + name;
    writeBytes(path, bytes);
    expectRefused({path, out}, kFailure, name, out, {path});
  }

  // Not regular files: reading them would never end (or block).
  const std::string fifo = folder_ + "/pipe.xyz";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expectRefused({fifo, out}, kFailure, "not a regular file", out, {});
  expectRefused({"/dev/zero", out}, kFailure, "not a regular file", out, {});

  const std::string nan_only = folder_ + "/nan_only.xyz";
  writeBytes(nan_only, "nan nan nan\nnan 1 2\n3 inf 4\n");
  expectRefused({nan_only, out}, kFailure, "no finite point", out, {nan_only});
}

TEST_F(CliErrors, UnreadableInputExitsWithOne)
{
  if (geteuid() == 0)
    GTEST_SKIP() << "root reads files whatever their permissions";
  const std::string locked = folder_ + "/locked.xyz";
  fs::copy_file(input_, locked);
  fs::permissions(locked, fs::perms::none);
  expectRefused({locked, folder_ + "/out.ply"}, kFailure, "locked.xyz", folder_ + "/out.ply", {});
  fs::permissions(locked, fs::perms::owner_all);
}

TEST_F(CliErrors, BadOutputsAreRefusedBeforeTheAlgorithmRuns)
{
  // No "stage" progress line: the refusal comes before any contraction.
  for (const std::string name : {"out.stl", "out", "out.ply.bak", "out.xyz"}) {
    SCOPED_TRACE(name);
    const std::string out = folder_ + "/" + name;
    expectRefused({input_, out}, kFailure, "unknown output extension", out, {input_});
  }
  const std::string deep = folder_ + "/no_such_folder/out.ply";
  expectRefused({input_, deep}, kFailure, "does not exist", deep, {input_});
  EXPECT_FALSE(fs::exists(folder_ + "/no_such_folder"));
  const std::string under_file = input_ + "/out.ply";
  expectRefused({input_, under_file}, kFailure, "does not exist", under_file, {input_});

  const std::string folder_named_ply = folder_ + "/looks_like.ply";
  fs::create_directory(folder_named_ply);
  expectRefused({input_, folder_named_ply}, kFailure, "is a folder", folder_named_ply, {input_});
  EXPECT_TRUE(fs::is_empty(folder_named_ply));

  for (int i = 0; i < runs_; ++i)
    EXPECT_EQ(readBytes(folder_ + "/run" + std::to_string(i) + ".stderr").find("stage "),
              std::string::npos)
        << "run " << i;
}

TEST_F(CliErrors, TheInputIsNeverOverwritten)
{
  std::string error;
  const std::string ply = folder_ + "/cloud.ply";
  const std::string pcd = folder_ + "/cloud.pcd";
  ASSERT_TRUE(writePointCloud(ply, yScan(300, 12), error)) << error;
  ASSERT_TRUE(writePointCloud(pcd, yScan(300, 13), error)) << error;
  fs::create_directory(folder_ + "/sub");
  fs::create_symlink(ply, folder_ + "/link.ply");
  fs::create_hard_link(pcd, folder_ + "/hard.pcd");

  const std::vector<std::pair<std::string, std::string>> same_file = {
      {ply, ply},
      {ply, folder_ + "/./cloud.ply"},
      {ply, folder_ + "/sub/../cloud.ply"},
      {ply, folder_ + "/link.ply"},
      {folder_ + "/link.ply", ply},
      {pcd, pcd},
      {pcd, folder_ + "/hard.pcd"},
  };
  for (const auto& [input, output] : same_file) {
    SCOPED_TRACE(input + " -> " + output);
    expectRefused({input, output}, kFailure, "the output is the input", output,
                  {ply, pcd, folder_ + "/link.ply", folder_ + "/hard.pcd"});
  }

  // Relative spellings too, from the folder itself.
  const std::string command = "cd " + shellQuote(folder_) + " && " + shellQuote(toolPath()) +
                              " cloud.ply ./cloud.ply >relative.out 2>relative.err";
  const std::string before = readBytes(ply);
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kFailure);
  EXPECT_NE(readBytes(folder_ + "/relative.err").find("the output is the input"),
            std::string::npos);
  EXPECT_EQ(readBytes(ply), before);
}

TEST_F(CliErrors, AlgorithmFailureIsReportedAndWritesNothing)
{
  // Coincident points have no extent: compute() refuses them with PCL_ERROR.
  pcl::PointCloud<pcl::PointXYZ> dot;
  for (int i = 0; i < 200; ++i)
    dot.push_back(pcl::PointXYZ(1.5f, -2.0f, 3.0f));
  const std::string input = folder_ + "/dot.pcd";
  std::string error;
  ASSERT_TRUE(writePointCloud(input, dot, error)) << error;
  const std::string out = folder_ + "/dot_skeleton.ply";
  expectRefused({input, out}, kFailure, "nothing written", out, {input});
  // The library's own reason reaches the user.
  EXPECT_NE(readBytes(folder_ + "/run0.stderr").find("[pcl::L1MedialSkeleton::compute]"),
            std::string::npos)
      << readBytes(folder_ + "/run0.stderr");
}
