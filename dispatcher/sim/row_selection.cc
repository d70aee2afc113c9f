#include "dispatcher/sim/row_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fleetplan::dispatcher::sim_detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Completions this far out are capped by the policy (ties): rows there are always listed.
constexpr double kSane = 1e11;
constexpr double kMargin = 1e-9;  // relative: far above rounding, far below a second

double margin(double x) {
  return kMargin * std::max(1.0, std::abs(x));
}
// a is later than b for sure.
bool beyond(double a, double b) {
  return a > b + margin(b);
}
// A lower bound that rounding cannot beat.
double shaved(double bound) {
  return bound - margin(bound);
}

// The `keep` rows with the least key so far (a max-heap by (key, row)), and of those the latest
// primary time (start, or waiting) and the latest finish.
class Least {
 public:
  explicit Least(int keep) : keep_(keep) {}
  void clear() { heap_.clear(); }
  void add(double key, int row) {
    const std::pair<double, int> entry{key, row};
    if (static_cast<int>(heap_.size()) < keep_) {
      heap_.push_back(entry);
      std::push_heap(heap_.begin(), heap_.end());
    } else if (entry < heap_.front()) {
      std::pop_heap(heap_.begin(), heap_.end());
      heap_.back() = entry;
      std::push_heap(heap_.begin(), heap_.end());
    }
  }
  bool full() const { return static_cast<int>(heap_.size()) >= keep_; }
  std::pair<double, double> last(const std::vector<double>& primary,
                                 const std::vector<double>& finish) const {
    std::pair<double, double> out{-kInfinity, -kInfinity};
    for (const auto& entry : heap_) {
      out.first = std::max(out.first, primary[entry.second]);
      out.second = std::max(out.second, finish[entry.second]);
    }
    return out;
  }

 private:
  int keep_;
  std::vector<std::pair<double, int>> heap_;
};

// The plain mobile rows by position: cells of side h, about two rows a cell.
struct Grid {
  double x0 = 0, y0 = 0, h = 1;
  int nx = 0, ny = 0;
  std::vector<int> first;  // per cell (x-major), where its rows start in `rows`; one past: end
  std::vector<int> rows;
  double top_speed = 0;
  double earliest_leave = kInfinity;

  // A cell index, also of a point outside the grid (bounded, so that no coordinate overflows).
  int cell_x(double x) const { return index((x - x0) / h); }
  int cell_y(double y) const { return index((y - y0) / h); }
  static int index(double cells) {
    constexpr double kFar = 1 << 24;
    return static_cast<int>(std::clamp(std::floor(cells), -kFar, kFar));
  }
};

Grid build_grid(const std::vector<SelectionRow>& rows, const std::vector<int>& members) {
  Grid grid;
  if (members.empty()) return grid;  // nothing searched (a road map)
  double x1 = -kInfinity, y1 = -kInfinity;
  grid.x0 = grid.y0 = kInfinity;
  for (int i : members) {
    grid.x0 = std::min(grid.x0, rows[i].from.x);
    grid.y0 = std::min(grid.y0, rows[i].from.y);
    x1 = std::max(x1, rows[i].from.x);
    y1 = std::max(y1, rows[i].from.y);
    grid.top_speed = std::max(grid.top_speed, rows[i].speed);
    grid.earliest_leave = std::min(grid.earliest_leave, rows[i].leave);
  }
  constexpr int kMaxCells = 1024;  // per side
  const double side = std::max(x1 - grid.x0, y1 - grid.y0);
  const double cells = std::clamp(std::sqrt(members.size() / 2.0), 1.0, double{kMaxCells});
  grid.h = side > 0 ? side / cells : 1;
  grid.nx = std::min(kMaxCells, grid.cell_x(x1) + 1);
  grid.ny = std::min(kMaxCells, grid.cell_y(y1) + 1);
  const auto cell_of = [&](int i) {
    const int cx = std::min(grid.nx - 1, grid.cell_x(rows[i].from.x));
    const int cy = std::min(grid.ny - 1, grid.cell_y(rows[i].from.y));
    return cx * grid.ny + cy;
  };
  grid.first.assign(static_cast<std::size_t>(grid.nx) * grid.ny + 1, 0);
  for (int i : members) ++grid.first[cell_of(i) + 1];
  for (std::size_t c = 1; c < grid.first.size(); ++c) grid.first[c] += grid.first[c - 1];
  grid.rows.resize(members.size());
  std::vector<int> fill(grid.first.begin(), grid.first.end() - 1);
  for (int i : members) grid.rows[fill[cell_of(i)]++] = i;  // members are in order: so is a cell
  return grid;
}

}  // namespace

std::vector<std::vector<int>> select_rows(const std::vector<SelectionRow>& rows,
                                          const std::vector<SelectionAction>& actions,
                                          const Eigen::MatrixXd& suitability, int keep,
                                          const RowTravel& road_travel) {
  const int n = static_cast<int>(rows.size());
  const int m = static_cast<int>(actions.size());
  // Off a road map, the plain mobile rows are searched by position; the others looked at all.
  std::vector<int> searched, scanned;
  for (int i = 0; i < n; ++i) {
    (!road_travel && rows[i].plain && rows[i].speed > 0 ? searched : scanned).push_back(i);
  }
  const Grid grid = build_grid(rows, searched);

  std::vector<double> start(n), finish(n), wait(n), leave(n);
  std::vector<int> late, early;
  Least late_start(keep), late_finish(keep), early_wait(keep), early_finish(keep);
  std::vector<std::vector<int>> listed(m);
  std::vector<int> deferrable;  // early rows of robots free now
  for (int j = 0; j < m; ++j) {
    const SelectionAction& action = actions[j];
    const double* capable = &suitability(0, j);
    std::vector<int>& out = listed[j];
    late.clear();
    early.clear();
    late_start.clear();
    late_finish.clear();
    early_wait.clear();
    early_finish.clear();
    // The times as the estimates and timed_values work them out (the same operations in the
    // same order), so that sooner here is sooner there.
    const auto visit = [&](int i) {
      if (capable[i] <= 0) return;
      const SelectionRow& row = rows[i];
      if (!row.plain) {
        out.push_back(i);
        return;
      }
      const double travel = row.speed == 0 ? 0
                            : road_travel  ? road_travel(i, j)
                                           : euclidean(row.from, action.at) / row.speed;
      const double arrival = row.leave + travel;
      const double span = group_span(action.duration, action.distance, row.speed);
      start[i] = std::max(arrival, action.ready);
      finish[i] = start[i] + span + action.tail;
      if (!(finish[i] < kSane)) {
        out.push_back(i);
      } else if (arrival < action.ready) {
        wait[i] = action.ready - arrival;
        leave[i] = action.ready - (arrival - row.free_at);
        early.push_back(i);
        early_wait.add(wait[i], i);
        early_finish.add(finish[i], i);
      } else {
        late.push_back(i);
        late_start.add(start[i], i);
        late_finish.add(finish[i], i);
      }
    };
    for (int i : scanned) visit(i);
    // A late row is beaten when `keep` late rows start and finish before it: the latest start
    // and finish of each set of beaters (none while a set is not full).
    std::pair<double, double> beaters[2];
    const auto take_beaters = [&] {
      const Least* sets[2] = {&late_start, &late_finish};
      for (int k = 0; k < 2; ++k) {
        beaters[k] = sets[k]->full() ? sets[k]->last(start, finish)
                                     : std::pair<double, double>{kInfinity, kInfinity};
      }
    };
    const auto beats_late = [&](double s, double f) {
      for (const auto& [last_start, last_finish] : beaters) {
        if (beyond(s, last_start) && beyond(f, last_finish)) return true;
      }
      return false;
    };
    if (!searched.empty()) {
      // Rings of cells around the action's: after ring k every row not yet seen is at least
      // k * h away. Stop once those all arrive after the ready time and are beaten.
      const int cx = grid.cell_x(action.at.x), cy = grid.cell_y(action.at.y);
      const int rings = std::max({cx, grid.nx - 1 - cx, cy, grid.ny - 1 - cy, 0});
      // The rings before the grid's nearest cell are empty.
      const int nearest = std::max({0, -cx, cx - (grid.nx - 1), -cy, cy - (grid.ny - 1)});
      for (int k = nearest; k <= rings; ++k) {
        const auto cell = [&](int x, int y) {
          if (x < 0 || y < 0 || x >= grid.nx || y >= grid.ny) return;
          const int c = x * grid.ny + y;
          for (int p = grid.first[c]; p < grid.first[c + 1]; ++p) visit(grid.rows[p]);
        };
        for (int x = std::max(cx - k, 0); x <= std::min(cx + k, grid.nx - 1); ++x) {
          cell(x, cy - k);
          if (k > 0) cell(x, cy + k);
        }
        for (int y = std::max(cy - k + 1, 0); y <= std::min(cy + k - 1, grid.ny - 1); ++y) {
          cell(cx - k, y);
          if (k > 0) cell(cx + k, y);
        }
        // How far the action's point is from the outside of the rings seen (at least k * h).
        const double ax = action.at.x - grid.x0, ay = action.at.y - grid.y0;
        const double away =
            std::max(k * grid.h, std::min({ax - (cx - k) * grid.h, (cx + k + 1) * grid.h - ax,
                                           ay - (cy - k) * grid.h, (cy + k + 1) * grid.h - ay}));
        const double start_bound = shaved(grid.earliest_leave + away / grid.top_speed);
        if (!beyond(start_bound, action.ready)) continue;  // farther rows may still be early
        const double finish_bound =
            shaved(start_bound + action.duration + action.distance / grid.top_speed + action.tail);
        take_beaters();
        if (beats_late(start_bound, finish_bound)) break;
      }
    }
    take_beaters();
    for (int i : late) {
      if (!beats_late(start[i], finish[i])) out.push_back(i);
    }
    if (static_cast<int>(early.size()) <= keep) {
      out.insert(out.end(), early.begin(), early.end());
    } else {
      // An early row is beaten when `keep` early rows wait less and finish no later. Less by a
      // margin on the clock's scale (the ready time's), as a start is later: waiting counts in
      // the value beside completion costs of that scale.
      const std::pair<double, double> sets[2] = {early_wait.last(wait, finish),
                                                 early_finish.last(wait, finish)};
      const double slack = margin(action.ready);
      for (int i : early) {
        const bool beaten = std::any_of(std::begin(sets), std::end(sets), [&](const auto& set) {
          return wait[i] > set.first + slack && finish[i] >= set.second;
        });
        if (!beaten) out.push_back(i);
      }
      // The deferral's robot for every moment: of the robots free now that could leave after
      // it, the first in order finishing soonest (timed_values' completion on) or the first in
      // order (off). From the earliest moment on: the one chosen among all, then among those
      // that may leave later than it, and so on (a few rounds: each is a record).
      deferrable.clear();
      for (int i : early) {
        if (!rows[i].prospective) deferrable.push_back(i);
      }
      for (const bool by_finish : {true, false}) {
        for (double after = -kInfinity;;) {
          int chosen = -1;
          for (int i : deferrable) {
            if (!(leave[i] > after)) continue;
            if (chosen < 0 || (by_finish ? (finish[i] < finish[chosen] ||
                                            (finish[i] == finish[chosen] && i < chosen))
                                         : i < chosen)) {
              chosen = i;
            }
          }
          if (chosen < 0) break;
          out.push_back(chosen);
          after = leave[chosen];
        }
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  return listed;
}

}  // namespace fleetplan::dispatcher::sim_detail
