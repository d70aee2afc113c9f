// Invariants of a run, checked from the result alone (tests run them on random scenarios).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "dispatcher/sim/separation.h"
#include "dispatcher/sim/simulator.h"

namespace fleetplan::dispatcher {
namespace {

constexpr double kSlack = 1e-6;

using Key = std::pair<std::string, std::string>;  // task id, action name

// When a robot held an action: from its assignment to its completion or its giving back.
struct Holding {
  std::string robot;
  double from = 0;
  double to = 1e300;  // still held at the end of the run
};

std::map<Key, std::vector<Holding>> holdings(const SimulationResult& result) {
  std::map<Key, std::vector<Holding>> out;
  for (const Event& event : result.events) {
    const Key key{event.task, event.action};
    if (event.kind == EventKind::kAssigned) {
      out[key].push_back({event.robot, event.time});
    } else if (event.kind == EventKind::kCompleted || event.kind == EventKind::kUnassigned) {
      auto it = out.find(key);
      if (it != out.end() && !it->second.empty() && it->second.back().robot == event.robot)
        it->second.back().to = event.time;
    }
  }
  return out;
}

// Temporal plans (separation.h): separated actions never held by one robot at the same time,
// and while an action with a present robot executes, the robot that did the companion step
// waits at it (unless that robot was out of service meanwhile).
void check_separations(const Task& task, const SimulationResult& result,
                       const std::map<Key, std::vector<Holding>>& held,
                       const std::map<Key, const ActionOutcome*>& outcomes,
                       const std::function<void(std::string)>& fail) {
  const ActionGraph& graph = task.graph;
  if (!has_temporal_demands(graph)) return;
  const PointOrder order(graph);
  const std::vector<Holding> none;
  const auto held_by = [&](int a) -> const std::vector<Holding>& {
    auto it = held.find({task.id, graph.actions[a].name});
    return it == held.end() ? none : it->second;
  };
  for (const Separation& s : separations(graph, order)) {
    for (const Holding& x : held_by(s.first)) {
      for (const Holding& y : held_by(s.second)) {
        if (x.robot == y.robot && x.from < y.to - kSlack && y.from < x.to - kSlack) {
          fail(fmt::format("{}/{} and {}/{} both held by {} at {} ({})", task.id,
                           graph.actions[s.first].name, task.id, graph.actions[s.second].name,
                           x.robot, std::max(x.from, y.from), s.why));
        }
      }
    }
  }
  for (int a = 0; a < static_cast<int>(graph.actions.size()); ++a) {
    for (const std::string& robot : graph.actions[a].present) {
      const int step = companion_step(graph, order, a, robot);
      if (step < 0) continue;
      const auto action = outcomes.find({task.id, graph.actions[a].name});
      const auto companion = outcomes.find({task.id, graph.actions[step].name});
      if (action == outcomes.end() || companion == outcomes.end() || !action->second->done ||
          !companion->second->done)
        continue;
      const double from = action->second->start, to = action->second->end;
      const std::string& who = companion->second->robot;
      double covered = 0;
      bool down = false;
      for (const Segment& seg : result.segments) {
        if (seg.robot != who) continue;
        const double overlap = std::min(seg.end, to) - std::max(seg.start, from);
        if (overlap <= 0) continue;
        if (seg.kind == SegmentKind::kDown) down = true;
        if (seg.kind == SegmentKind::kWait && seg.task == task.id &&
            seg.action == graph.actions[a].name)
          covered += overlap;
      }
      if (!down && covered < to - from - kSlack) {
        fail(fmt::format("{}/{} ran [{}, {}) without {} ({}, who did {}) waiting at it", task.id,
                         graph.actions[a].name, from, to, robot, who, graph.actions[step].name));
      }
    }
  }
}

// What the checks below share: the run's outcomes and segments, indexed once.
struct RunIndex {
  std::map<Key, const ActionOutcome*> outcomes;
  std::map<std::string, const TaskOutcome*> tasks;
  std::map<Key, double> executed;  // execute segments' minutes per action
  std::map<Key, std::set<std::string>> executors;
  std::map<Key, std::vector<Holding>> held;
  std::map<std::string, bool> out_of_service;  // at the end of the run

  const ActionOutcome* outcome(const std::string& task, const std::string& action) const {
    const auto it = outcomes.find({task, action});
    return it == outcomes.end() ? nullptr : it->second;
  }
};

using Fail = std::function<void(std::string)>;

void events_in_time_order(const SimulationResult& result, const Fail& fail) {
  for (std::size_t k = 1; k < result.events.size(); ++k) {
    if (result.events[k].time < result.events[k - 1].time) {
      fail(fmt::format("event {} at {} comes after one at {}", k, result.events[k].time,
                       result.events[k - 1].time));
      return;
    }
  }
}

// No action held by two robots: an action is assigned again only after it was given back.
void one_holder_per_action(const SimulationResult& result, const Fail& fail) {
  std::map<Key, std::string> holder;
  for (const Event& event : result.events) {
    const Key key{event.task, event.action};
    if (event.kind == EventKind::kAssigned) {
      auto [it, inserted] = holder.try_emplace(key, event.robot);
      if (!inserted && !it->second.empty()) {
        fail(fmt::format("{}/{} assigned to {} while {} holds it", event.task, event.action,
                         event.robot, it->second));
      }
      it->second = event.robot;
    } else if (event.kind == EventKind::kUnassigned) {
      holder[key].clear();
    }
  }
}

// A robot out of service does nothing: no assignment, trip, start or completion between its
// robot_failed / robot_left and its robot_recovered / robot_joined. A robot whose first fleet
// event is a join is not in the fleet before it. Returns who is out of service at the end.
std::map<std::string, bool> out_of_service_does_nothing(const Scenario& scenario,
                                                        const SimulationResult& result,
                                                        const Fail& fail) {
  std::map<std::string, bool> out_of_service;
  std::map<std::string, const FleetEvent*> first;
  for (const FleetEvent& event : scenario.events) {
    auto [it, inserted] = first.try_emplace(event.robot, &event);
    if (!inserted && event.time < it->second->time) it->second = &event;
  }
  for (const auto& [robot, event] : first) {
    out_of_service[robot] = event->kind == FleetEventKind::kJoin;
  }
  for (const Event& event : result.events) {
    switch (event.kind) {
      case EventKind::kRobotFailed:
      case EventKind::kRobotLeft:
        out_of_service[event.robot] = true;
        break;
      case EventKind::kRobotRecovered:
      case EventKind::kRobotJoined:
        out_of_service[event.robot] = false;
        break;
      case EventKind::kAssigned:
      case EventKind::kDeparted:
      case EventKind::kArrived:
      case EventKind::kStarted:
      case EventKind::kResumed:
      case EventKind::kPreempted:
      case EventKind::kCompleted:
        if (out_of_service[event.robot]) {
          fail(fmt::format("{} out of service, yet {} {}/{} at {}", event.robot,
                           to_string(event.kind), event.task, event.action, event.time));
        }
        break;
      default:
        break;
    }
  }
  return out_of_service;
}

// No robot doing two things at once (being out of service is one thing: kDown bars).
void one_thing_at_a_time(const SimulationResult& result, const Fail& fail) {
  std::map<std::string, std::vector<const Segment*>> by_robot;
  for (const Segment& segment : result.segments) {
    if (segment.end < segment.start) {
      fail(fmt::format("segment of {} ends before it starts", segment.robot));
    }
    by_robot[segment.robot].push_back(&segment);
  }
  for (auto& [robot, segments] : by_robot) {
    std::sort(segments.begin(), segments.end(),
              [](const Segment* a, const Segment* b) { return a->start < b->start; });
    for (std::size_t k = 1; k < segments.size(); ++k) {
      if (segments[k]->start < segments[k - 1]->end - kSlack) {
        fail(fmt::format("{} does two things at once: {}/{} [{}, {}) and {}/{} [{}, {})", robot,
                         segments[k - 1]->task, segments[k - 1]->action, segments[k - 1]->start,
                         segments[k - 1]->end, segments[k]->task, segments[k]->action,
                         segments[k]->start, segments[k]->end));
      }
    }
  }
}

// Every execute segment by the action's one robot (work lost to a fault, kAborted, is not
// counted).
void one_executor_per_action(const RunIndex& run, const Fail& fail) {
  for (const auto& [key, robots] : run.executors) {
    if (robots.size() > 1) {
      fail(fmt::format("{}/{} executed by several robots", key.first, key.second));
    }
  }
}

// Every action has an outcome; one not done says why and is not left with a robot out of
// service; one done started after its task's release and, when durations are the listed ones
// (simulations), executed for its duration.
void outcomes_account_for_actions(const Task& task, const RunIndex& run, bool listed_durations,
                                  const Fail& fail) {
  for (const Action& action : task.graph.actions) {
    const ActionOutcome* outcome = run.outcome(task.id, action.name);
    if (outcome == nullptr) {
      fail(fmt::format("{}/{} has no outcome", task.id, action.name));
      continue;
    }
    if (!outcome->done && outcome->reason.empty()) {
      fail(fmt::format("{}/{} not done and no reason given", task.id, action.name));
    }
    if (!outcome->done && !outcome->robot.empty()) {
      const auto down = run.out_of_service.find(outcome->robot);
      if (down != run.out_of_service.end() && down->second) {
        fail(fmt::format("{}/{} left with {}, which is out of service", task.id, action.name,
                         outcome->robot));
      }
    }
    if (!outcome->done) continue;
    if (outcome->start < task.release - kSlack) {
      fail(fmt::format("{}/{} started before its task's release", task.id, action.name));
    }
    const auto ran_it = run.executed.find({task.id, action.name});
    const double ran = ran_it == run.executed.end() ? 0 : ran_it->second;
    if (listed_durations &&
        std::abs(ran - action.duration) > 1e-6 * std::max(1.0, action.duration)) {
      fail(fmt::format("{}/{} executed for {} min, its duration is {}", task.id, action.name, ran,
                       action.duration));
    }
  }
}

// A binding group stays on one robot; it changes hands only when its robot gave it back (a
// fault: the rest of the group moves on together) between the two members' executions.
void binding_groups_stay_together(const Task& task, const SimulationResult& result,
                                  const RunIndex& run, const Fail& fail) {
  std::map<std::string, std::vector<const ActionOutcome*>> group_members;
  for (const Action& action : task.graph.actions) {
    const ActionOutcome* outcome = run.outcome(task.id, action.name);
    if (outcome != nullptr && !action.binding_group.empty() && !outcome->robot.empty()) {
      group_members[action.binding_group].push_back(outcome);
    }
  }
  for (auto& [group, members] : group_members) {
    std::stable_sort(members.begin(), members.end(), [](const auto* a, const auto* b) {
      return (a->done ? a->start : 1e300) < (b->done ? b->start : 1e300);
    });
    for (std::size_t k = 1; k < members.size(); ++k) {
      const ActionOutcome& before = *members[k - 1];
      const ActionOutcome& after = *members[k];
      if (before.robot == after.robot) continue;
      const double from = before.done ? before.end : 0;
      const double to = after.done ? after.start : 1e300;
      const bool given_back =
          std::any_of(result.events.begin(), result.events.end(), [&](const Event& e) {
            return e.kind == EventKind::kUnassigned && e.robot == before.robot &&
                   e.task == task.id && e.time >= from - kSlack && e.time <= to + kSlack;
          });
      if (!given_back) {
        fail(fmt::format("binding group {} of task {} split between {} and {}", group, task.id,
                         before.robot, after.robot));
      }
    }
  }
}

// An action starts only after its predecessors in the task's graph are done.
void precedences_kept(const Task& task, const RunIndex& run, const Fail& fail) {
  const ActionGraph& graph = task.graph;
  for (const auto& [pred, succ] : graph.edges) {
    const ActionOutcome* before = run.outcome(task.id, graph.actions[pred].name);
    const ActionOutcome* after = run.outcome(task.id, graph.actions[succ].name);
    if (!before || !after || !after->done) continue;
    if (!before->done || after->start < before->end - kSlack) {
      fail(fmt::format("{}/{} started at {} before its predecessor {} was done", task.id,
                       after->action, after->start, before->action));
    }
  }
}

// Orderings on actions of earlier tasks (Task::after, the world's dependencies).
void earlier_tasks_first(const Task& task, const RunIndex& run, const Fail& fail) {
  const ActionGraph& graph = task.graph;
  for (const TaskDependency& d : task.after) {
    if (d.action < 0 || d.action >= static_cast<int>(graph.actions.size())) continue;
    const ActionOutcome* before = run.outcome(d.before_task, d.before_action);
    const ActionOutcome* after = run.outcome(task.id, graph.actions[d.action].name);
    if (!before || !after || !after->done) continue;
    if (!before->done || after->start < before->end - kSlack) {
      fail(fmt::format("{}/{} started at {} before {}/{} of an earlier task was done", task.id,
                       after->action, after->start, d.before_task, d.before_action));
    }
  }
}

// Timed orderings: `to`'s start/end not before `from`'s (first start, end).
void timed_orderings_kept(const Task& task, const RunIndex& run, const Fail& fail) {
  const ActionGraph& graph = task.graph;
  for (const TimedOrdering& o : graph.timed_orderings) {
    if (o.from < 0 || o.to < 0 || o.from >= static_cast<int>(graph.actions.size()) ||
        o.to >= static_cast<int>(graph.actions.size()))
      continue;
    const ActionOutcome* from = run.outcome(task.id, graph.actions[o.from].name);
    const ActionOutcome* to = run.outcome(task.id, graph.actions[o.to].name);
    if (!from || !to || !to->done) continue;
    const double from_point = o.from_end ? from->end : from->start;
    const double to_point = o.to_end ? to->end : to->start;
    if ((o.from_end && !from->done) || (from->done && to_point < from_point - kSlack)) {
      fail(fmt::format("{}/{} {} at {} before {}/{} {} at {} (timed ordering)", task.id, to->action,
                       o.to_end ? "ended" : "started", to_point, task.id, from->action,
                       o.from_end ? "ended" : "started", from_point));
    }
  }
}

// Every task has an outcome, and one done after its deadline counts as missed.
void deadlines_counted(const Task& task, const RunIndex& run, const Fail& fail) {
  const auto t = run.tasks.find(task.id);
  if (t == run.tasks.end()) {
    fail(fmt::format("task {} has no outcome", task.id));
  } else if (t->second->done && t->second->completion > task.deadline + kSlack &&
             !t->second->deadline_missed) {
    fail(fmt::format("task {} finished after its deadline, not counted as missed", task.id));
  }
}

RunIndex index_run(const SimulationResult& result) {
  RunIndex run;
  for (const ActionOutcome& outcome : result.actions) {
    run.outcomes[{outcome.task, outcome.action}] = &outcome;
  }
  for (const TaskOutcome& task : result.tasks) run.tasks[task.id] = &task;
  for (const Segment& segment : result.segments) {
    if (segment.kind != SegmentKind::kExecute) continue;
    run.executed[{segment.task, segment.action}] += segment.end - segment.start;
    run.executors[{segment.task, segment.action}].insert(segment.robot);
  }
  run.held = holdings(result);
  return run;
}

}  // namespace

std::vector<std::string> check_invariants(const Scenario& scenario, const SimulationResult& result,
                                          bool listed_durations) {
  std::vector<std::string> problems;
  const Fail fail = [&](std::string message) { problems.push_back(std::move(message)); };
  events_in_time_order(result, fail);
  one_holder_per_action(result, fail);
  RunIndex run = index_run(result);
  run.out_of_service = out_of_service_does_nothing(scenario, result, fail);
  one_thing_at_a_time(result, fail);
  one_executor_per_action(run, fail);
  for (const Task& task : scenario.tasks) {
    outcomes_account_for_actions(task, run, listed_durations, fail);
    binding_groups_stay_together(task, result, run, fail);
    precedences_kept(task, run, fail);
    earlier_tasks_first(task, run, fail);
    timed_orderings_kept(task, run, fail);
    check_separations(task, result, run.held, run.outcomes, fail);
    deadlines_counted(task, run, fail);
  }
  return problems;
}

}  // namespace fleetplan::dispatcher
