// The clairvoyant optimum's model of a scenario (internal to bench/optimum/): indices instead
// of names, travel times per robot between the places that matter, and per action who may do
// it, what may come right before it on one robot and the least time from its end to its
// task's end. build_model() makes it; the bound and the search (optimum_search.h) read it.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher::bench::optimum_detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct ActionInfo {
  int task = 0;
  int index = 0;     // within the task
  int group = 0;     // global binding unit (a group, or the action alone)
  int location = 0;  // index of its place
  int capability = 0;
  int rank = 0;  // topological rank within its task
  double duration = 0;
  double tail = 0;         // least time from its end to its task's end (durations, group travel)
  std::vector<int> preds;  // global ids
  std::vector<int> succs;
};

struct GroupInfo {
  int task = 0;
  std::vector<int> members;  // global ids, topological order
  std::vector<int> robots;   // able to do every member
};

struct TaskInfo {
  double release = 0;
  std::vector<int> actions;  // global ids, topological order
  std::vector<int> groups;
};

struct Model {
  int robots = 0;
  int locations = 0;
  int capabilities = 0;
  std::vector<ActionInfo> actions;
  std::vector<GroupInfo> groups;
  std::vector<TaskInfo> tasks;
  std::vector<int> robot_location;                  // start place
  std::vector<int> robot_kind;                      // interchangeable robots share a kind
  std::vector<std::vector<int>> capability_robots;  // per capability: robots that have it
  std::vector<double> travel;                       // robots x locations x locations, minutes
  std::vector<std::vector<char>> may_do;            // robot x group
  // actions x actions: lead[x * n + y], the least trip into x's place from y's place over the
  // robots able to do both; +infinity when y cannot come right before x on one robot (y is x,
  // or comes after x in its task's graph, or nobody can do both).
  std::vector<double> lead;
  // robots x actions x actions: the same for one robot (+infinity if it cannot do both).
  std::vector<double> robot_lead;

  double time(int r, int from, int to) const {
    return travel[(static_cast<std::size_t>(r) * locations + from) * locations + to];
  }
};

// Whether the robot can do the action at all: it has the capability and, if fixed, the action
// is within its reach; on a road map, the action's place can be reached from its start.
bool robot_may_do(const Scenario& scenario, const Robot& robot, const Action& action);

// Throws std::invalid_argument for what the optimum does not model (timed orderings, present
// robots, fleet events) or when some action can be done by nobody (optimum.h).
Model build_model(const Scenario& scenario);

}  // namespace fleetplan::dispatcher::bench::optimum_detail
