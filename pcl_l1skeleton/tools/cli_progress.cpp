/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include "cli_progress.h"

#include <array>
#include <cstdio>

namespace pcl
{
namespace l1skeleton
{
namespace cli
{
std::string
stageLine(const ContractionState& state)
{
  if (!state.end_of_stage)
    return {};
  std::array<std::size_t, 4> count{}; // indexed by SampleLabel
  if (state.labels)
    for (const SampleLabel label : *state.labels)
      if (static_cast<std::size_t>(label) < count.size())
        ++count[static_cast<std::size_t>(label)];
  char line[256];
  std::snprintf(line, sizeof(line),
                "stage %d: h=%.6g iterations=%d non-branch=%zu branch=%zu bridge=%zu removed=%zu",
                state.stage, state.h, state.iteration,
                count[static_cast<std::size_t>(SampleLabel::NonBranch)],
                count[static_cast<std::size_t>(SampleLabel::Branch)],
                count[static_cast<std::size_t>(SampleLabel::Bridge)],
                count[static_cast<std::size_t>(SampleLabel::Removed)]);
  return line;
}

} // namespace cli
} // namespace l1skeleton
} // namespace pcl
