/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 * pcl_l1_skeleton interrupted by SIGINT, SIGTERM or SIGKILL while it computes: no output
 * file and no temporary file appear, a previous output is left byte for byte, and the
 * input is untouched.
 */
#include "cli/cli_test_utils.h"

#include <pcl_l1skeleton/io/cloud_io.h>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>

extern char** environ;

using namespace cli_test;
using pcl::l1skeleton::io::writePointCloud;

namespace
{
/** The first progress line comes after the first contraction stage; a sanitizer build is
 *  about ten times slower than a release build, so the wait is generous. */
constexpr std::chrono::seconds kStageWait{180};
/** A killed process is gone at once; this only guards against a tool that ignores SIGINT
 *  or SIGTERM, which is then killed and the test fails. */
constexpr std::chrono::seconds kExitWait{60};

/** A file's bytes and modification time, to tell that it was not touched. */
struct Snapshot
{
  std::string bytes;
  struct timespec mtime = {};
};

Snapshot
snapshotOf(const std::string& path)
{
  Snapshot snapshot;
  snapshot.bytes = readBytes(path);
  struct stat info = {};
  if (::stat(path.c_str(), &info) == 0)
    snapshot.mtime = info.st_mtim;
  return snapshot;
}

void
expectUntouched(const std::string& path, const Snapshot& before)
{
  const Snapshot after = snapshotOf(path);
  EXPECT_EQ(after.bytes, before.bytes) << path << " changed";
  EXPECT_EQ(after.mtime.tv_sec, before.mtime.tv_sec) << path << " was written to";
  EXPECT_EQ(after.mtime.tv_nsec, before.mtime.tv_nsec) << path << " was written to";
}

/** The names of the entries of a folder, sorted. */
std::set<std::string>
entriesOf(const std::string& folder)
{
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    names.insert(entry.path().filename().string());
  return names;
}

/** One run of the tool as a child process, stdout and stderr in files, TMPDIR set to a
 *  folder of the test so that a temporary file left anywhere by the tool is seen. */
class Child
{
public:
  Child(const std::vector<std::string>& args,
        const std::string& stdout_path,
        const std::string& stderr_path,
        const std::string& tmpdir)
      : stderr_path_(stderr_path)
  {
    // Everything the child needs is built before fork(): between fork() and exec() only
    // async-signal-safe calls are allowed (the test process may have threads).
    std::vector<std::string> arguments = {toolPath()};
    arguments.insert(arguments.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : arguments)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> environment;
    for (char** e = environ; *e; ++e)
      if (std::strncmp(*e, "TMPDIR=", 7) != 0)
        environment.emplace_back(*e);
    environment.push_back("TMPDIR=" + tmpdir);
    std::vector<char*> envp;
    for (std::string& e : environment)
      envp.push_back(e.data());
    envp.push_back(nullptr);
    const int out = ::open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (out < 0 || err < 0 || in < 0) {
      ADD_FAILURE() << "cannot open the capture files: " << std::strerror(errno);
    }
    else {
      pid_ = ::fork();
      if (pid_ == 0) {
        // dup2 clears FD_CLOEXEC on the copies, so only 0, 1 and 2 survive exec.
        if (::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0)
          ::_exit(126);
        ::execve(argv[0], argv.data(), envp.data());
        ::_exit(127);
      }
      if (pid_ < 0)
        ADD_FAILURE() << "fork failed: " << std::strerror(errno);
    }
    for (const int fd : {out, err, in})
      if (fd >= 0)
        ::close(fd);
  }

  ~Child()
  {
    // A test that failed half way must not leave the tool running.
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  Child(const Child&) = delete;
  Child&
  operator=(const Child&) = delete;

  bool
  started() const
  {
    return pid_ > 0;
  }

  /** Wait until stderr contains text while the child still runs; false when the child
   *  exited first or the wait timed out. */
  bool
  waitForStderr(const std::string& text, std::chrono::seconds limit)
  {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      if (readBytes(stderr_path_).find(text) != std::string::npos)
        return true;
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        status_ = status;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  /** Send sig and wait for the child to end; its wait status, or -1 when it outlived
   *  kExitWait (it is then killed). */
  int
  signalAndWait(int sig)
  {
    if (reaped_)
      return status_;
    ::kill(pid_, sig);
    const auto deadline = std::chrono::steady_clock::now() + kExitWait;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return status;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }

private:
  std::string stderr_path_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
};

class CliInterrupt : public ::testing::TestWithParam<int>
{
protected:
  void
  SetUp() override
  {
    // Parameterized names end in "/0", "/1": not a path.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : name)
      if (c == '/')
        c = '_';
    const std::string root = freshFolder("interrupt_" + name);
    work_ = root + "/work";
    logs_ = root + "/logs";
    tmp_ = root + "/tmp";
    for (const std::string& f : {work_, logs_, tmp_})
      fs::create_directories(f);
    input_ = work_ + "/torus.pcd";
    std::string error;
    // 20000 points with a zero convergence tolerance and a slow radius growth: every stage
    // runs all its iterations, so the run lasts tens of seconds after its first stage (it
    // is never let finish); the first progress line comes within a second (release build).
    ASSERT_TRUE(writePointCloud(input_, torusScan(20000, 1.0, 0.15, 5), error)) << error;
  }

  /** The arguments of a long run from input_ to output. */
  std::vector<std::string>
  longRun(const std::string& output) const
  {
    return {input_,   output, "--tolerance", "0", "--growth", "0.05", "--min-relative-growth",
            "0",      "--max-stages", "60", "--seed", "3"};
  }

  /** Start a long run to output, wait for its first progress line (the contraction has
   *  started, the output is not written yet), send sig, and check that the signal ended
   *  it. */
  void
  interruptWhileComputing(const std::string& output, int sig)
  {
    Child child(longRun(output), logs_ + "/stdout", logs_ + "/stderr", tmp_);
    ASSERT_TRUE(child.started());
    ASSERT_TRUE(child.waitForStderr("stage 0:", kStageWait))
        << "no progress line, or the tool ended first:\n"
        << readBytes(logs_ + "/stderr");
    const int status = child.signalAndWait(sig);
    ASSERT_NE(status, -1) << "the tool outlived " << strsignal(sig) << " by "
                          << kExitWait.count() << " s";
    // The default action of the three signals: the run was cut short, not finished.
    ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status << "\n"
                                     << readBytes(logs_ + "/stderr");
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(readBytes(logs_ + "/stdout"), "") << "a summary, as if it had finished";
  }

  std::string work_; //!< input and outputs only
  std::string logs_; //!< the child's stdout and stderr
  std::string tmp_;  //!< the child's TMPDIR
  std::string input_;
};

std::string
signalName(const ::testing::TestParamInfo<int>& info)
{
  switch (info.param) {
  case SIGINT:
    return "SIGINT";
  case SIGTERM:
    return "SIGTERM";
  default:
    return "SIGKILL";
  }
}

} // namespace

TEST_P(CliInterrupt, NoOutputAndNoTemporaryFileIsLeft)
{
  const Snapshot input = snapshotOf(input_);
  const std::string output = work_ + "/torus_skeleton.ply";
  interruptWhileComputing(output, GetParam());

  EXPECT_FALSE(fs::exists(output));
  // Only the input is left: no output, no ".torus_skeleton.ply.tmp.<pid>".
  EXPECT_EQ(entriesOf(work_), std::set<std::string>{"torus.pcd"});
  EXPECT_TRUE(entriesOf(tmp_).empty());
  expectUntouched(input_, input);
}

TEST_P(CliInterrupt, APreviousOutputIsKeptByteForByte)
{
  // A real previous result: a quick run of the same tool on a small cloud, into the file
  // that the interrupted run will target. It also shows that the tool does write its output
  // when not interrupted, so the absence checks above are not vacuous.
  const std::string small = work_ + "/small.xyz";
  std::string error;
  ASSERT_TRUE(writePointCloud(small, yScan(300, 21), error)) << error;
  const std::string output = work_ + "/skeleton.obj";
  const ToolRun first = runTool({small, output, "--quiet"}, logs_, "first");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::exists(output));
  const Snapshot previous = snapshotOf(output);
  ASSERT_NE(previous.bytes.find("\nl "), std::string::npos) << "no edge in:\n" << previous.bytes;
  const Snapshot input = snapshotOf(input_);

  interruptWhileComputing(output, GetParam());

  expectUntouched(output, previous);
  EXPECT_EQ(entriesOf(work_), (std::set<std::string>{"skeleton.obj", "small.xyz", "torus.pcd"}));
  EXPECT_TRUE(entriesOf(tmp_).empty());
  expectUntouched(input_, input);
}

INSTANTIATE_TEST_SUITE_P(Signals, CliInterrupt, ::testing::Values(SIGINT, SIGTERM, SIGKILL),
                         signalName);
