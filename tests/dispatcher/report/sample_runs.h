// Hand-made runs for the report tests (the reports must not depend on the simulator).
#pragma once

#include <string>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher::samples {

inline Action make_action(const std::string& name, const std::string& capability, Point at,
                          double duration) {
  Action a;
  a.name = name;
  a.capability = capability;
  a.location.point = at;
  a.duration = duration;
  return a;
}

// Two robots (mover, arm), task "1" (pick then move, normal) and task "2" (emergency move).
inline Scenario sample_scenario() {
  Scenario s;
  s.name = "sample";
  s.source_file = "sample.yaml";
  Robot mover;
  mover.name = "mover";
  mover.capabilities["move"] = 0.9;
  Robot arm;
  arm.name = "arm";
  arm.capabilities["pick"] = 0.9;
  arm.start.point = {5, 0};
  arm.speed = 0;
  arm.reach = 1.5;
  s.robots.push_back(mover);
  s.robots.push_back(arm);
  Task t1;
  t1.id = "1";
  t1.release = 0;
  t1.graph.actions.push_back(make_action("pick", "pick", {5, 1}, 3));
  t1.graph.actions.push_back(make_action("move", "move", {4, 1}, 2));
  t1.graph.edges = {{0, 1}};
  Task t2;
  t2.id = "2";
  t2.release = 2;
  t2.priority = Priority::kEmergency;
  t2.graph.actions.push_back(make_action("move", "move", {1, 1}, 1));
  s.tasks = {t1, t2};
  return s;
}

// `wait_scale` multiplies the waiting, so that two runs differ.
inline SimulationResult sample_run(const std::string& policy, double wait_scale = 1) {
  SimulationResult r;
  r.policy = policy;
  r.scenario = "sample";
  r.segments = {
      {"arm", SegmentKind::kExecute, 0, 3, "1", "pick", false},
      {"mover", SegmentKind::kTravel, 0, 1, "1", "move", false},
      {"mover", SegmentKind::kWait, 1, 1 + 2 * wait_scale, "1", "move", false},
      {"mover", SegmentKind::kExecute, 3, 5, "1", "move", false},
      {"mover", SegmentKind::kTravel, 5, 6, "2", "move", true},
      {"mover", SegmentKind::kExecute, 6, 7, "2", "move", true},
  };
  r.events = {
      {0, EventKind::kTaskReleased, "", "1", "", ""},
      {0, EventKind::kAuction, "", "", "", "actions=2 bidders=2"},
      {0, EventKind::kAssigned, "arm", "1", "pick", ""},
      {3, EventKind::kCompleted, "arm", "1", "pick", ""},
  };
  r.actions = {{"1", "pick", "arm", true, 0, 3, ""},
               {"1", "move", "mover", true, 3, 5, ""},
               {"2", "move", "", false, -1, -1, "no robot has capability <fly>"}};
  r.tasks = {{"1", false, 0, kNoDeadline, 0, 5, true, false, ""},
             {"2", true, 2, 4, -1, -1, false, true, ""}};
  r.rounds = {{0, 2, 2, 3, 1e-5, 12.5}, {2, 1, 1, 1, 1e-5, 8}};
  Metrics& m = r.metrics;
  m.total_wait = 2 * wait_scale;
  m.robots = {{"mover", 2 * wait_scale, 2, 3, 0, 1}, {"arm", 0, 0, 3, 4, 1}};
  m.total_travel = 2;
  m.total_busy = 6;
  m.total_idle = 4;
  m.mean_response = 0;
  m.mean_completion = 5;
  m.emergency_response = 4;
  m.makespan = 7;
  m.deadline_misses = 1;
  m.busy_cv = 0.0;
  m.tasks_done = 1;
  m.tasks_total = 2;
  m.actions_not_done = 1;
  return r;
}

}  // namespace fleetplan::dispatcher::samples
