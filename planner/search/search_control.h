// Enforces time and memory limits from inside search and reports progress, as Fast Downward
// does: a line per new best heuristic value and a periodic status line on stderr.
#pragma once

#include <string>
#include <vector>

#include "planner/search/search_algorithm.h"

namespace fleetplan::planner {

// Resident set size of this process, in bytes (0 if unknown).
std::size_t current_memory_bytes();

class SearchControl {
 public:
  SearchControl(const SearchLimits& limits, const std::vector<Heuristic*>& heuristics,
                SearchStatistics& statistics);

  // Call once per expansion, fetch or successor; checks the limits every so often and throws LimitReached.
  void tick() {
    if (++ticks_ % kTicksPerCheck == 0) check();
  }
  // A freshly evaluated state's heuristic values (same order as the heuristics); logs and
  // returns true when one of them is a new best (progress, which boosts preferred operators).
  bool report(const std::vector<int>& h_values, long long g);
  // Logs the statistics line (also called before LimitReached is thrown).
  void log_statistics(const std::string& what) const;
  double elapsed_seconds() const;

 private:
  static constexpr int kTicksPerCheck = 32;
  void check();

  SearchLimits limits_;
  std::vector<std::string> names_;
  std::vector<int> best_;
  SearchStatistics& statistics_;
  SearchClock::time_point start_, next_progress_, next_memory_check_;
  long long ticks_ = 0;
};

}  // namespace fleetplan::planner
