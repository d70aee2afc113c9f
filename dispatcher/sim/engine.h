// The simulator's state and event loop (internal to sim/; the API is simulator.h).
//
// engine.cc: the event loop, robot movement and execution, task bookkeeping.
// rounds.cc: building a policy's RoundProblem from the fleet's state and applying its answer;
//            the static "can anybody ever do this" check at release.
#pragma once

#include <cstdint>
#include <queue>
#include <string>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/policies/policy.h"
#include "dispatcher/sim/result.h"
#include "dispatcher/sim/simulator.h"

namespace fleetplan::dispatcher::sim_detail {

enum class ActionStatus { kPending, kOpen, kHeld, kDone, kImpossible };

struct ActionState {
  int task = 0;
  int index = 0;  // within the task
  const Action* action = nullptr;
  std::vector<int> successors;  // global ids
  int preds_left = 0;
  int group_rep = -1;      // global id of the binding group's offered action (self if none)
  std::vector<int> group;  // rep only: every member, topological order, rep first
  int topo_rank = 0;
  std::vector<int> capability_ids;  // rep only: capabilities the group needs
  // rep only, while on offer: per robot, c of eq. 9 if it can ever do the group, else 0
  // (capabilities, reach, road map); computed once at release.
  std::vector<double> suitability;
  ActionStatus status = ActionStatus::kPending;
  int robot = -1;
  double remaining = 0;
  bool started = false;
  double first_start = -1;
  double end = -1;
  std::string reason;
};

struct RobotRun {
  Location position;        // where it stands, or where its current trip started
  std::vector<int> agenda;  // held actions, in order of service
  RobotState state = RobotState::kIdle;
  int target = -1;  // action it travels to, waits at or executes
  Location destination;
  double depart = 0;
  double arrive = 0;
  double exec_start = 0;
  std::uint64_t token = 0;  // bumped to cancel a scheduled arrival or finish
  bool segment_open = false;
  SegmentKind segment_kind = SegmentKind::kWait;
  double segment_start = 0;
  int segment_action = -1;
  std::vector<double> suitability;  // per capability id; 0 = lacks it
};

struct TaskRun {
  std::vector<int> actions;  // global ids in task order
  bool released = false;
  int left = 0;
  double first_start = -1;
  double completion = -1;
  bool done = false;
  bool missed = false;
};

enum class QueuedKind { kFinish = 0, kArrive = 1, kRelease = 2 };

struct QueuedEvent {
  double time = 0;
  QueuedKind kind = QueuedKind::kRelease;
  int index = 0;  // robot or task
  std::uint64_t token = 0;
  std::uint64_t seq = 0;
  bool operator>(const QueuedEvent& o) const {
    if (time != o.time) return time > o.time;
    if (kind != o.kind) return kind > o.kind;
    if (index != o.index) return index > o.index;
    return seq > o.seq;
  }
};

class Engine {
 public:
  Engine(const Scenario& scenario, const SimulationOptions& options);
  SimulationResult run();

 private:
  // engine.cc
  void push(double time, QueuedKind kind, int index, std::uint64_t token);
  void release(int task);
  void arrive(int robot);
  void finish(int robot);
  void advance(int robot);
  int choose_target(const RobotRun& robot) const;
  bool at_location(int robot, int action) const;
  void depart(int robot, int action);
  void start(int robot, int action);
  void pause(int robot);
  Location current_location(int robot) const;
  void open_segment(int robot, SegmentKind kind, int action);
  void close_segment(int robot);
  void emit(EventKind kind, int robot, int action, std::string detail = {});
  void emit_task(EventKind kind, int task, std::string detail = {});
  void finalize(bool stopped);  // outcomes.cc
  bool is_emergency(int action) const;
  bool ready(int action) const { return actions_[action].preds_left == 0; }

  // rounds.cc
  void index_capabilities();
  void mark_impossible(int task);
  bool can_ever_do(int robot, int rep) const;
  double bid_distance(int robot, int action) const;
  int allocation_round();  // returns the number of assignments made
  void assign(int robot, int rep);

  const Scenario& scenario_;
  SimulationOptions options_;
  std::unique_ptr<Policy> policy_;
  double epsilon_ = 0;
  double now_ = 0;
  std::uint64_t seq_ = 0;
  std::priority_queue<QueuedEvent, std::vector<QueuedEvent>, std::greater<>> queue_;
  std::vector<ActionState> actions_;
  std::vector<RobotRun> robots_;
  std::vector<TaskRun> tasks_;
  std::vector<std::string> capability_names_;
  std::vector<int> open_reps_;  // offered group representatives, in release order
  std::vector<char> dirty_;     // robots to re-decide after this batch
  SimulationResult result_;
};

}  // namespace fleetplan::dispatcher::sim_detail
