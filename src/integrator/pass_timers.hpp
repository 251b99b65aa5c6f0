// Wall seconds of each pass of the step, summed over a run: where a scene's time goes, in
// summary.json (seconds_<pass>) for any case and thread count, so scaling and profiles need no
// profiler. A steady_clock read costs some tens of nanoseconds, a pass some milliseconds.
#pragma once

#include <array>
#include <chrono>

namespace ghostfsi {

struct PassTimers {
  enum Pass : int {
    neighbour_search,  // particle binning and reordering, wall segments re-binned
    fluid_pass,        // pair terms (6)-(9), (12) with the line of sight
    wall_pass,         // ghost or mirror particles (19)-(29) and their segment forces
    structure,         // FEM sub-steps and the segment forces applied to the nodes
    density_filter,    // (14)
    open_boundaries,   // inlet and outlet buffers
    integration,       // kicks, drift, equation of state, step limits
    output,            // fields, probes, checkpoints
    exchange,          // MPI: slab re-cuts, migration, halo (zero on one rank)
    kCount
  };
  static constexpr std::array<const char*, kCount> names{
      "neighbour_search", "fluid_pass",  "wall_pass", "structure", "density_filter",
      "open_boundaries",  "integration", "output",    "exchange"};
  std::array<double, kCount> seconds{};
};

// Adds the time from its construction to its destruction to one pass.
class ScopedPass {
 public:
  ScopedPass(PassTimers& timers, PassTimers::Pass pass)
      : timers_(timers), pass_(pass), start_(std::chrono::steady_clock::now()) {}
  ScopedPass(const ScopedPass&) = delete;
  ScopedPass& operator=(const ScopedPass&) = delete;
  ~ScopedPass() {
    timers_.seconds[pass_] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  PassTimers& timers_;
  PassTimers::Pass pass_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ghostfsi
