/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/evaluation/report_child.h>

#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string.h> // strsignal (POSIX)
#include <exception>
#include <iostream>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
namespace
{
constexpr int kChildFailed = 3;

std::string
systemError(const char* call)
{
  return std::string(call) + " failed: " + std::strerror(errno);
}

/** \brief The child's side: run the work, send its text, leave without running the
 *  parent's atexit handlers or static destructors (they belong to the parent). */
[[noreturn]] void
childMain(const std::function<bool(std::string&)>& work, int fd)
{
  std::string output;
  bool ok = false;
  try {
    ok = work(output);
  }
  catch (const std::exception& e) {
    output = std::string("exception: ") + e.what();
  }
  catch (...) {
    output = "unknown exception";
  }
  std::size_t sent = 0;
  while (sent < output.size()) {
    const ssize_t n = ::write(fd, output.data() + sent, output.size() - sent);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      _exit(kChildFailed);
    sent += static_cast<std::size_t>(n);
  }
  ::close(fd);
  // _exit does not flush: what the work printed must not be lost.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  _exit(ok ? 0 : kChildFailed);
}
} // namespace

bool
runInChild(const std::function<bool(std::string& output)>& work, ChildRun& run, std::string& error)
{
  run = ChildRun();
  error.clear();
  int fds[2];
  if (::pipe(fds) != 0) {
    error = systemError("pipe");
    return false;
  }
  // Buffered output of the parent would otherwise be copied into the child and printed twice.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    error = systemError("fork");
    ::close(fds[0]);
    ::close(fds[1]);
    return false;
  }
  if (pid == 0) {
    ::close(fds[0]);
    childMain(work, fds[1]);
  }
  ::close(fds[1]);

  // Read to the end before waiting: a child whose text exceeds the pipe's buffer blocks
  // until it is read.
  char buffer[65536];
  bool read_failed = false;
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0) {
      read_failed = true;
      error = systemError("read");
      break;
    }
    if (n == 0)
      break;
    run.output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);

  int status = 0;
  struct rusage usage;
  std::memset(&usage, 0, sizeof(usage));
  pid_t waited;
  do
    waited = ::wait4(pid, &status, 0, &usage);
  while (waited < 0 && errno == EINTR);
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (waited < 0) {
    error = systemError("wait4");
    return false;
  }
#ifdef __APPLE__
  run.peak_rss_mib = static_cast<double>(usage.ru_maxrss) / (1024.0 * 1024.0); // bytes
#else
  run.peak_rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0; // KiB
#endif
  if (read_failed)
    return false;
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    error = "the child process was killed by signal " + std::to_string(signal) + " (" +
            ::strsignal(signal) + ")";
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = "the child process failed" + (run.output.empty() ? std::string() : ": " + run.output);
    return false;
  }
  return true;
}

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
