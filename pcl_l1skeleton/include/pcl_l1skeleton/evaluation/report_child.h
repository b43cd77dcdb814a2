/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <functional>
#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace evaluation
{
/** \brief What runInChild measured. */
struct ChildRun
{
  /** \brief The text the work produced (its error message when it failed). */
  std::string output;
  /** \brief Wall time from the fork to the child's exit, as the parent saw it. */
  double wall_seconds = 0.0;
  /** \brief Peak resident set size of the child (ru_maxrss from wait4), in MiB. */
  double peak_rss_mib = 0.0;
};

/** \brief Run work in a forked child process, pass its text back through a pipe, and
 *  measure the child's peak memory.
 *
 * The peak is the child's own high-water mark: it starts from the resident pages the child
 * shares with the parent at the fork (the program, its libraries and whatever the parent
 * holds) and grows with what the work allocates, so every run has its own peak whatever ran
 * before it, which getrusage(RUSAGE_SELF) in one process, or RUSAGE_CHILDREN (a maximum over
 * all children), cannot give.
 * \note POSIX only. Call it from a process that has no other thread (no OpenMP pool
 *  either): the child gets the calling thread alone, and a lock another thread held at the
 *  fork would never be released in the child.
 * \param[in] work runs in the child; it fills its output and returns true on success. An
 *  exception it throws fails the run with the exception's message.
 * \param[out] run the output, time and peak, also filled when false is returned if the
 *  child ran
 * \param[out] error when false is returned: the work's failure and output, the signal that
 *  ended the child, or the system call that failed
 * \return true when the work returned true */
bool
runInChild(const std::function<bool(std::string& output)>& work, ChildRun& run, std::string& error);

} // namespace evaluation
} // namespace l1skeleton
} // namespace pcl
