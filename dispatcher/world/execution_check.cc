#include "dispatcher/world/execution_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

namespace fleetplan::dispatcher {

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : " ") + item;
  return out;
}

// A step started and not finished yet: its effects wait for its end.
struct Running {
  int task = 0;
  int action = 0;
  std::string robot;
  World::Effects effects;
};

class Replay {
 public:
  Replay(const Scenario& scenario, const std::vector<WorldTask>& tasks)
      : scenario_(scenario), tasks_(tasks) {
    for (int t = 0; t < static_cast<int>(scenario.tasks.size()); ++t) {
      task_of_[scenario.tasks[t].id] = t;
      const ActionGraph& graph = scenario.tasks[t].graph;
      for (int a = 0; a < static_cast<int>(graph.actions.size()); ++a) {
        action_of_[{t, graph.actions[a].name}] = a;
      }
      World* world = t < static_cast<int>(tasks.size()) ? tasks[t].world : nullptr;
      if (world != nullptr && !states_.count(world)) states_[world] = world->initial_state();
    }
  }

  ExecutionReport run(const SimulationResult& result, const std::vector<Observation>& observed) {
    std::size_t next = 0;
    for (std::size_t i = 0; i < result.events.size(); ++i) {
      for (; next < observed.size() && observed[next].before_event <= i; ++next) {
        observe(observed[next]);
      }
      const Event& e = result.events[i];
      switch (e.kind) {
        case EventKind::kStarted:
          started(e);
          break;
        case EventKind::kCompleted:
          completed(e);
          break;
        case EventKind::kTaskCompleted:
          task_done(e);
          break;
        case EventKind::kResumed:  // after a fault that gave it back, the robot goes on
          if (!running(e)) started(e);
          break;
        case EventKind::kActionFailed:
        case EventKind::kUnassigned:
          abandoned(e);  // a failed or aborted execution: its effects never happen
          break;
        default:
          break;
      }
    }
    return std::move(report_);
  }

 private:
  void observe(const Observation& o) {
    if (o.world == nullptr) return;
    auto state = states_.find(o.world);
    if (state == states_.end()) state = states_.emplace(o.world, o.world->initial_state()).first;
    for (const planner::GroundAtom& atom : o.clear) state->second.shared.erase(atom);
    for (const planner::GroundAtom& atom : o.set) state->second.shared.insert(atom);
  }

  // The step an event names, in its task's world; nullopt outside any world.
  struct Located {
    int task;
    int action;
    World* world;
    WorldStep step;
  };
  std::optional<Located> locate(const Event& e) {
    const auto t = task_of_.find(e.task);
    if (t == task_of_.end() || t->second >= static_cast<int>(tasks_.size())) return std::nullopt;
    World* world = tasks_[t->second].world;
    const auto a = action_of_.find({t->second, e.action});
    if (world == nullptr || a == action_of_.end()) return std::nullopt;
    const Action& action = scenario_.tasks[t->second].graph.actions[a->second];
    if (action.step.empty()) return std::nullopt;
    return Located{t->second, a->second, world, world->resolve(action.step)};
  }

  void fail(const Event& e, const std::string& text) {
    report_.violations.push_back(fmt::format("at {:.3f}: {}/{} by {}: {}", e.time, e.task,
                                             e.action, e.robot.empty() ? "nobody" : e.robot,
                                             text));
  }

  void started(const Event& e) {
    std::optional<Located> at = locate(e);
    if (!at) return;
    ++report_.steps;
    World& world = *at->world;
    WorldState& state = states_[at->world];
    const std::vector<std::string> unmet = world.unmet_precondition(state, at->task, at->step);
    if (!unmet.empty()) {
      fail(e, fmt::format("{} started while {} is false", at->step.text, join(unmet)));
    } else {
      // Overlapping steps must be independent: the precondition holds whatever they do first.
      WorldState with_running = state;
      std::string beside;
      for (const Running& r : running_) {
        if (r.task >= static_cast<int>(tasks_.size()) || tasks_[r.task].world != at->world) continue;
        world.apply(with_running, r.task, r.effects);
        beside += (beside.empty() ? "" : ", ") + step_name(r);
      }
      const std::vector<std::string> racy =
          beside.empty() ? std::vector<std::string>{}
                         : world.unmet_precondition(with_running, at->task, at->step);
      if (!racy.empty()) {
        fail(e, fmt::format("{} overlaps {}, which would make {} false: the steps are not "
                            "independent",
                            at->step.text, beside, join(racy)));
      }
    }
    std::erase_if(running_, [&](const Running& r) {
      return r.task == at->task && r.action == at->action;  // started afresh after a fault
    });
    running_.push_back(Running{at->task, at->action, e.robot,
                               world.effects(state, at->task, at->step)});
  }

  void completed(const Event& e) {
    std::optional<Located> at = locate(e);
    if (!at) return;
    const auto it = std::find_if(running_.begin(), running_.end(), [&](const Running& r) {
      return r.task == at->task && r.action == at->action;
    });
    if (it == running_.end()) {
      fail(e, at->step.text + " finished without having started");
      return;
    }
    const Running done = *it;
    running_.erase(it);
    for (const Running& other : running_) {
      if (tasks_[other.task].world != at->world) continue;
      if (opposite(*at->world, done.effects, other.effects, done.task == other.task)) {
        fail(e, fmt::format("{} and {} overlap and write one fact in opposite directions",
                            at->step.text, step_name(other)));
      }
    }
    at->world->apply(states_[at->world], at->task, done.effects);
  }

  bool running(const Event& e) {
    std::optional<Located> at = locate(e);
    return !at || std::any_of(running_.begin(), running_.end(), [&](const Running& r) {
             return r.task == at->task && r.action == at->action;
           });
  }

  void abandoned(const Event& e) {
    std::optional<Located> at = locate(e);
    if (!at) return;
    std::erase_if(running_, [&](const Running& r) {
      return r.task == at->task && r.action == at->action;
    });
  }

  void task_done(const Event& e) {
    const auto t = task_of_.find(e.task);
    if (t == task_of_.end() || t->second >= static_cast<int>(tasks_.size())) return;
    World* world = tasks_[t->second].world;
    if (world == nullptr) return;
    ++report_.goals;
    const std::vector<std::string> unmet =
        world->unmet_goal(states_[world], t->second, tasks_[t->second].goal);
    if (!unmet.empty()) {
      report_.violations.push_back(fmt::format("at {:.3f}: task {} reported done while its goal "
                                               "is not reached: {} is false",
                                               e.time, e.task, join(unmet)));
    }
  }

  // Two tasks' placeholder facts are different facts (each task has its own mobile_1).
  static bool opposite(const World& world, const World::Effects& a, const World::Effects& b,
                       bool same_task) {
    auto meets = [&](const std::vector<planner::GroundAtom>& xs,
                     const std::vector<planner::GroundAtom>& ys) {
      for (const auto& x : xs) {
        if (!same_task && world.is_own(x)) continue;
        if (std::find(ys.begin(), ys.end(), x) != ys.end()) return true;
      }
      return false;
    };
    return meets(a.adds, b.deletes) || meets(a.deletes, b.adds);
  }

  std::string step_name(const Running& r) const {
    const Task& task = scenario_.tasks[r.task];
    return fmt::format("{}/{} ({}, by {})", task.id, task.graph.actions[r.action].name,
                       task.graph.actions[r.action].step, r.robot);
  }

  const Scenario& scenario_;
  const std::vector<WorldTask>& tasks_;
  std::map<std::string, int> task_of_;
  std::map<std::pair<int, std::string>, int> action_of_;
  std::map<World*, WorldState> states_;
  std::vector<Running> running_;
  ExecutionReport report_;
};

}  // namespace

ExecutionReport check_execution(const Scenario& scenario, const std::vector<WorldTask>& tasks,
                                const SimulationResult& result,
                                const std::vector<Observation>& observations) {
  return Replay(scenario, tasks).run(result, observations);
}

}  // namespace fleetplan::dispatcher
