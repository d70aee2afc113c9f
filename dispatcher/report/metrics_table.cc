#include "dispatcher/report/metrics_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

#include "dispatcher/report/comparison.h"

namespace fleetplan::dispatcher {

namespace {

std::string minutes(double value) {
  return fmt::format("{:.2f}", value);
}

bool has_down_time(const SimulationResult& result) {
  return std::any_of(result.metrics.robots.begin(), result.metrics.robots.end(),
                     [](const RobotMetrics& m) { return m.down > 0; });
}

struct MetricRow {
  const char* label;
  std::function<std::string(const SimulationResult&)> cell;
};

const std::vector<MetricRow>& metric_rows() {
  static const std::vector<MetricRow> rows = {
      {"total wait (min)", [](const auto& r) { return minutes(r.metrics.total_wait); }},
      {"makespan (min)", [](const auto& r) { return minutes(r.metrics.makespan); }},
      {"mean response (min)", [](const auto& r) { return minutes(r.metrics.mean_response); }},
      {"mean completion (min)", [](const auto& r) { return minutes(r.metrics.mean_completion); }},
      {"emergency response (min)",
       [](const auto& r) {
         return has_emergency_tasks(r) ? minutes(r.metrics.emergency_response) : std::string("-");
       }},
      {"deadline misses", [](const auto& r) { return std::to_string(r.metrics.deadline_misses); }},
      {"busy cv (balance)", [](const auto& r) { return fmt::format("{:.3f}", r.metrics.busy_cv); }},
      {"total travel (min)", [](const auto& r) { return minutes(r.metrics.total_travel); }},
      {"total busy (min)", [](const auto& r) { return minutes(r.metrics.total_busy); }},
      {"total idle (min)", [](const auto& r) { return minutes(r.metrics.total_idle); }},
      {"tasks done",
       [](const auto& r) {
         return fmt::format("{}/{}", r.metrics.tasks_done, r.metrics.tasks_total);
       }},
      {"actions not done",
       [](const auto& r) { return std::to_string(r.metrics.actions_not_done); }},
      {"allocation rounds", [](const auto& r) { return std::to_string(r.rounds.size()); }},
  };
  return rows;
}

std::string metrics_section(const std::vector<SimulationResult>& results) {
  std::vector<std::string> header{"metric"};
  for (const auto& r : results) header.push_back(r.policy);
  TextTable table(header);
  for (const MetricRow& row : metric_rows()) {
    std::vector<std::string> cells{row.label};
    for (const auto& r : results) cells.push_back(row.cell(r));
    table.add_row(std::move(cells));
  }
  // Robot faults (scenario events, live reports): shown only for runs that had some.
  if (std::any_of(results.begin(), results.end(),
                  [](const auto& r) { return r.metrics.robot_faults > 0 || has_down_time(r); })) {
    std::vector<std::string> faults{"robot faults"}, lost{"lost work (min)"};
    for (const auto& r : results) {
      faults.push_back(std::to_string(r.metrics.robot_faults));
      lost.push_back(minutes(r.metrics.lost_work));
    }
    table.add_row(std::move(faults));
    table.add_row(std::move(lost));
  }
  // Action failures and plans made again (docs/world.md): shown only for runs that had some.
  if (std::any_of(results.begin(), results.end(),
                  [](const auto& r) { return r.metrics.action_failures > 0; })) {
    std::vector<std::string> failures{"action failures"}, replans{"tasks planned again"},
        recovered{"tasks recovered"}, seconds{"replanning (s)"};
    for (const auto& r : results) {
      failures.push_back(std::to_string(r.metrics.action_failures));
      replans.push_back(std::to_string(r.metrics.replans));
      recovered.push_back(std::to_string(r.metrics.tasks_recovered));
      seconds.push_back(fmt::format("{:.4f}", r.metrics.replanning_seconds));
    }
    table.add_row(std::move(failures));
    table.add_row(std::move(replans));
    table.add_row(std::move(recovered));
    table.add_row(std::move(seconds));
  }
  // The paper's comparison: each policy's total waiting time against greedy's.
  if (const SimulationResult* greedy = find_policy(results, "greedy");
      greedy && results.size() > 1) {
    std::vector<std::string> cells{"wait vs greedy"};
    for (const auto& r : results) {
      const auto change = percent_change(greedy->metrics.total_wait, r.metrics.total_wait);
      cells.push_back(&r == greedy ? "-" : change ? fmt::format("{:+.1f}%", *change) : "n/a");
    }
    table.add_row(std::move(cells));
  }
  return table.format();
}

std::string robots_section(const SimulationResult& result) {
  // The "down" column (out of service) only when some robot was.
  const bool down = has_down_time(result);
  std::vector<std::string> header{"robot", "wait", "travel", "busy", "idle", "actions"};
  if (down) header.push_back("down");
  TextTable table(header);
  for (const RobotMetrics& m : result.metrics.robots) {
    std::vector<std::string> cells{m.robot,           minutes(m.wait),
                                   minutes(m.travel), minutes(m.busy),
                                   minutes(m.idle),   std::to_string(m.actions_done)};
    if (down) cells.push_back(minutes(m.down));
    table.add_row(std::move(cells));
  }
  return table.format();
}

// task/action -> who did it under each policy; "!" marks emergency tasks.
std::string assignments_section(const Scenario& scenario,
                                const std::vector<SimulationResult>& results) {
  std::vector<std::string> header{"task", "action", "release"};
  for (const auto& r : results) header.push_back(r.policy);
  TextTable table(header, 2);
  // (task, action) -> outcome, per run: scenarios may have thousands of tasks.
  std::vector<std::map<std::pair<std::string, std::string>, const ActionOutcome*>> outcomes;
  for (const auto& r : results) {
    auto& index = outcomes.emplace_back();
    for (const ActionOutcome& a : r.actions) index.emplace(std::pair{a.task, a.action}, &a);
  }
  for (const Task& task : scenario.tasks) {
    for (const Action& action : task.graph.actions) {
      std::vector<std::string> cells{task.id + (task.is_emergency() ? " !" : ""), action.name,
                                     minutes(task.release)};
      for (const auto& index : outcomes) {
        const auto it = index.find({task.id, action.name});
        if (it == index.end()) {
          cells.push_back("?");
        } else if (it->second->done) {
          cells.push_back(it->second->robot + " @" + minutes(it->second->start));
        } else {
          cells.push_back("not done");
        }
      }
      table.add_row(std::move(cells));
    }
  }
  return table.format();
}

}  // namespace

std::string TextTable::format() const {
  std::vector<std::size_t> widths(header_.size(), 0);
  auto widen = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size() && i < widths.size(); ++i) {
      widths[i] = std::max(widths[i], cells[i].size());
    }
  };
  widen(header_);
  for (const auto& row : rows_) widen(row);
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t i = 0; i < widths.size(); ++i) {
      const std::string cell = i < cells.size() ? cells[i] : "";
      if (i > 0) text += "  ";
      if (i < label_columns_) {
        text += fmt::format("{:<{}}", cell, widths[i]);
      } else {
        text += fmt::format("{:>{}}", cell, widths[i]);
      }
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out << text << "\n";
  };
  line(header_);
  std::size_t total = 0;
  for (std::size_t w : widths) total += w;
  out << std::string(total + 2 * (widths.size() - 1), '-') << "\n";
  for (const auto& row : rows_) line(row);
  return out.str();
}

std::string format_metrics_table(const Scenario& scenario,
                                 const std::vector<SimulationResult>& results) {
  std::ostringstream out;
  out << "scenario " << scenario.name << ": " << scenario.robots.size() << " robots, "
      << scenario.tasks.size() << " tasks";
  if (!scenario.source_file.empty()) out << " (" << scenario.source_file << ")";
  out << "\n\n" << metrics_section(results);
  for (const auto& r : results) {
    out << "\nrobots under " << r.policy << " (minutes)\n" << robots_section(r);
  }
  out << "\nwho did what (robot @ start minute; ! = emergency task)\n"
      << assignments_section(scenario, results);
  for (const auto& r : results) {
    std::vector<const ActionOutcome*> open;
    for (const auto& a : r.actions) {
      if (!a.done) open.push_back(&a);
    }
    if (open.empty()) continue;
    out << "\nunfinished actions under " << r.policy << "\n";
    for (const ActionOutcome* a : open) {
      out << "  task " << a->task << " action " << a->action
          << (a->robot.empty() ? "" : " (held by " + a->robot + ")") << ": "
          << (a->reason.empty() ? "no reason given" : a->reason) << "\n";
    }
  }
  return out.str();
}

}  // namespace fleetplan::dispatcher
