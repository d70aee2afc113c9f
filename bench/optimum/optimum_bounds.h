// The clairvoyant optimum's machine bounds (internal to bench/optimum/): the least k-th
// completions of some work on robots available from given times, one machine as fast as all of
// them - without release dates (capacity_completions()) and with them (srpt_completions()).
// Search::bound() (optimum_bounds.cc, with the rest of the search's bound) combines them with
// the per-task bounds.
#pragma once

#include <vector>

namespace fleetplan::dispatcher::bench::optimum_detail {

// ---------------------------------------------------------------------------------------------
// Capacity: by time t the robots available from `avail` (ascending) have worked at most
// V(t) = sum over r of max(0, t - avail[r]) minutes. Finishing k jobs needs at least the k
// smallest works W_k, so the k-th completion of any schedule is at least V^-1(W_k) (the
// preemptive shortest-first schedule on one machine as fast as all of them). `work` is sorted
// in place; the k-th completion bound goes to (*out)[k], ascending.
void capacity_completions(std::vector<double>* work, const std::vector<double>& avail,
                          std::vector<double>* out);

// With release dates: a preemptive machine whose speed at time t is the number of robots
// available by then (`avail`, ascending), under shortest remaining processing time. Schrage
// (1968): SRPT completes as many jobs as possible by every time - also when the speed varies
// (measure time in work done) - so its k-th completion bounds the k-th one of any schedule of
// that work on those robots. Completions go to `out`, ascending; `left` is scratch.
struct Job {
  double release = 0;
  double work = 0;
};

void srpt_completions(std::vector<Job>* jobs, const std::vector<double>& avail,
                      std::vector<double>* out, std::vector<double>* left);

}  // namespace fleetplan::dispatcher::bench::optimum_detail
