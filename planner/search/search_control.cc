#include "planner/search/search_control.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <fstream>

#include "planner/errors.h"

namespace fleetplan::planner {

SearchLimits SearchLimits::from(double time_limit_s, std::size_t memory_limit_mb) {
  SearchLimits limits;
  if (time_limit_s > 0 && time_limit_s < 1e9) {
    limits.deadline = SearchClock::now() + std::chrono::duration_cast<SearchClock::duration>(
                                               std::chrono::duration<double>(time_limit_s));
  }
  limits.memory_limit_bytes = memory_limit_mb * 1024 * 1024;
  return limits;
}

long long plan_cost(const GroundTask& task, const std::vector<OperatorId>& plan) {
  long long cost = 0;
  for (OperatorId o : plan) cost += task.operators[o].cost;
  return cost;
}

std::size_t current_memory_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t total_pages = 0, resident_pages = 0;
  if (!(statm >> total_pages >> resident_pages)) return 0;
  return resident_pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

SearchControl::SearchControl(const SearchLimits& limits, const std::vector<Heuristic*>& heuristics,
                             SearchStatistics& statistics)
    : limits_(limits),
      best_(heuristics.size(), kDeadEnd),
      statistics_(statistics),
      start_(SearchClock::now()),
      next_progress_(start_ + std::chrono::duration_cast<SearchClock::duration>(
                                  std::chrono::duration<double>(limits.progress_interval_s))),
      next_memory_check_(start_) {
  for (const Heuristic* h : heuristics) names_.push_back(h->name());
}

double SearchControl::elapsed_seconds() const {
  return std::chrono::duration<double>(SearchClock::now() - start_).count();
}

bool SearchControl::report(const std::vector<int>& h_values, long long g) {
  bool progress = false;
  for (std::size_t i = 0; i < h_values.size() && i < best_.size(); ++i) {
    if (h_values[i] >= best_[i]) continue;
    const bool first = best_[i] == kDeadEnd;
    best_[i] = h_values[i];
    progress = progress || !first;
    spdlog::info("{} heuristic value for {}: {} [g={}, {} evaluated, {} expanded, t={:.3f}s]",
                 first ? "Initial" : "New best", names_[i], h_values[i], g, statistics_.evaluated,
                 statistics_.expanded, elapsed_seconds());
  }
  return progress;
}

void SearchControl::log_statistics(const std::string& what) const {
  const double t = elapsed_seconds();
  std::string best;
  for (std::size_t i = 0; i < best_.size(); ++i) {
    best += fmt::format("{}{}={}", i ? " " : "", names_[i],
                        best_[i] == kDeadEnd ? std::string("-") : std::to_string(best_[i]));
  }
  spdlog::info(
      "{}: {} expanded, {} evaluated, {} generated, {} reopened, {} dead ends, "
      "{} states, best h {}, {:.0f} states/s, {:.1f} MB, t={:.3f}s",
      what, statistics_.expanded, statistics_.evaluated, statistics_.generated,
      statistics_.reopened, statistics_.dead_ends, statistics_.registered_states, best,
      t > 0 ? statistics_.expanded / t : 0.0, current_memory_bytes() / 1048576.0, t);
}

void SearchControl::check() {
  const auto now = SearchClock::now();
  if (now >= limits_.deadline) {
    statistics_.seconds = elapsed_seconds();
    log_statistics("Time limit reached");
    throw LimitReached("time limit reached during search");
  }
  if (limits_.memory_limit_bytes > 0 && now >= next_memory_check_) {
    next_memory_check_ = now + std::chrono::milliseconds(100);
    const std::size_t used = current_memory_bytes();
    if (used > limits_.memory_limit_bytes) {
      statistics_.seconds = elapsed_seconds();
      log_statistics("Memory limit reached");
      throw LimitReached(
          fmt::format("memory limit reached during search ({:.0f} MB used)", used / 1048576.0));
    }
  }
  if (now >= next_progress_) {
    next_progress_ = now + std::chrono::duration_cast<SearchClock::duration>(
                               std::chrono::duration<double>(limits_.progress_interval_s));
    log_statistics("Progress");
  }
}

}  // namespace fleetplan::planner
