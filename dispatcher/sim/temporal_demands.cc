// What a temporal plan's graph asks of the allocation (separation.h): separated actions never
// on one robot while both are unfinished, and present robots held at an action's location.
//
// Separation is enforced where a round's problem is built (rounds.cc): a robot blocked from a
// group gets c_ij = 0 for it, so every policy - auction, greedy, optimal-round and any other -
// keeps it without knowing. A robot that holds X, or is bound to it by a binding group, cannot
// take Y while X is unfinished, and the reverse; nor may it take X when it is the only robot left
// that could do Y (then Y would never find a second robot). A fault gives X back to the auction
// and lifts the block with it; a preempted X is still held and still blocks.
//
// Present robots (Action::present): when the companion step is done, its robot is reserved for
// the action - it takes part in no round, does only what must start before the action ends
// (its other held work waits), goes to the action's location and waits there (a wait segment of
// that action: waiting time in the metrics, a wait bar in the Gantt chart) until the action ends.
// The action starts only when every reserved robot stands there. A reserved robot that fails keeps
// its reservation and comes back to it when it recovers; one that leaves for good makes the
// action impossible (if not started yet), with the reason.
#include <fmt/format.h>

#include <algorithm>

#include "dispatcher/sim/engine.h"
#include "dispatcher/sim/separation.h"

namespace fleetplan::dispatcher::sim_detail {

void Engine::index_temporal_demands(int t) {
  const ActionGraph& graph = scenario_.tasks[t].graph;
  tasks_[t].temporal = has_temporal_demands(graph);
  if (!tasks_[t].temporal) return;
  const PointOrder order(graph);
  const std::vector<int>& ids = tasks_[t].actions;
  for (const Separation& s : separations(graph, order)) {
    actions_[ids[s.first]].separated.emplace_back(ids[s.second], s.why);
    actions_[ids[s.second]].separated.emplace_back(ids[s.first], s.why);
  }
  const int n = static_cast<int>(graph.actions.size());
  for (int a = 0; a < n; ++a) {
    if (graph.actions[a].present.empty()) continue;
    ActionState& state = actions_[ids[a]];
    for (const std::string& robot : graph.actions[a].present) {
      const int step = companion_step(graph, order, a, robot);
      if (step < 0) continue;  // the plan has no step of that robot before it (docs/temporal.md)
      state.companions.push_back(ids[step]);
      actions_[ids[step]].reserves_for.push_back(ids[a]);
    }
    // What must start before the action ends: the reserved robot may still do it (else the
    // action could wait for its own present robot).
    for (int b = 0; b < n; ++b) {
      if (order.before(b, false, a, true)) state.must_precede.push_back(ids[b]);
    }
  }
}

bool Engine::companions_present(int action) const {
  for (int step : actions_[action].companions) {
    const ActionState& companion = actions_[step];
    if (companion.status != ActionStatus::kDone || companion.robot < 0) return false;
    const RobotRun& robot = robots_[companion.robot];
    if (robot.state != RobotState::kWaiting || robot.target != action) return false;
  }
  return true;
}

bool Engine::separation_blocks(int r, int rep) const {
  if (!tasks_[actions_[rep].task].temporal) return false;
  for (int member : actions_[rep].group) {
    if (actions_[member].status == ActionStatus::kDone) continue;
    for (const auto& [other, why] : actions_[member].separated) {
      const ActionState& partner = actions_[other];
      if (partner.status == ActionStatus::kHeld && partner.robot == r) return true;
      if (partner.status != ActionStatus::kOpen || partner.group_rep == rep) continue;
      // Taking this one would leave the partner nobody: r is the only robot that could do it.
      const std::vector<double>& can = actions_[partner.group_rep].suitability;
      bool somebody_else = false;
      for (int k = 0; k < static_cast<int>(can.size()) && !somebody_else; ++k) {
        somebody_else = k != r && can[k] > 0;
      }
      if (!somebody_else) return true;
    }
  }
  return false;
}

std::string Engine::separation_conflict(int rep) const {
  const ActionState& state = actions_[rep];
  if (!tasks_[state.task].temporal) return {};
  for (int member : state.group) {
    if (actions_[member].status == ActionStatus::kDone) continue;
    for (const auto& [other, why] : actions_[member].separated) {
      const ActionState& partner = actions_[other];
      if (partner.status == ActionStatus::kDone || partner.status == ActionStatus::kImpossible)
        continue;
      if (partner.group_rep == rep) {
        return fmt::format("{}: they need two robots, but binding group {} puts both on one", why,
                           state.action->binding_group);
      }
      if (partner.status != ActionStatus::kOpen) continue;
      // Two robots, one for each side: impossible only when a single robot can do either.
      const std::vector<double>& mine = state.suitability;
      const std::vector<double>& theirs = actions_[partner.group_rep].suitability;
      std::vector<int> able;
      for (int r = 0; r < static_cast<int>(robots_.size()); ++r) {
        const bool a = r < static_cast<int>(mine.size()) && mine[r] > 0;
        const bool b = r < static_cast<int>(theirs.size()) && theirs[r] > 0;
        if (a || b) able.push_back(r);
      }
      if (able.size() == 1) {
        return fmt::format("{}: they need two robots, and only {} can do either", why,
                           scenario_.robots[able.front()].name);
      }
    }
  }
  return {};
}

// Open groups whose separations nobody can satisfy any more (at release, after a fault) are
// impossible, with the reason naming the orderings.
void Engine::check_separations(const std::vector<int>& reps) {
  std::vector<std::pair<int, std::string>> work;
  for (int rep : reps) {
    if (actions_[rep].status != ActionStatus::kOpen || actions_[rep].group_rep != rep) continue;
    const std::string why = separation_conflict(rep);
    if (why.empty()) continue;
    for (int member : actions_[rep].group) work.emplace_back(member, why);
  }
  propagate_impossible(std::move(work));
}

void Engine::release_reservations(int action) {
  for (int r = 0; r < static_cast<int>(robots_.size()); ++r) {
    std::vector<int>& reserved = robots_[r].reserved_for;
    const auto it = std::find(reserved.begin(), reserved.end(), action);
    if (it == reserved.end()) continue;
    reserved.erase(it);
    dirty_[r] = 1;
  }
}

// The companion step `step` is done on robot r: r is reserved for the actions it serves.
void Engine::reserve(int r, int step) {
  for (int action : actions_[step].reserves_for) {
    const ActionStatus status = actions_[action].status;
    if (status == ActionStatus::kDone || status == ActionStatus::kImpossible) continue;
    std::vector<int>& reserved = robots_[r].reserved_for;
    if (std::find(reserved.begin(), reserved.end(), action) == reserved.end())
      reserved.push_back(action);
  }
}

bool Engine::reserved_may_do(const RobotRun& robot, int action) const {
  return std::any_of(robot.reserved_for.begin(), robot.reserved_for.end(), [&](int held_for) {
    const std::vector<int>& before = actions_[held_for].must_precede;
    return std::find(before.begin(), before.end(), action) != before.end();
  });
}

// A reserved robot that leaves for good: what it stays for can never start.
void Engine::drop_reservations(int r) {
  if (may_serve(r) || robots_[r].reserved_for.empty()) return;
  std::vector<std::pair<int, std::string>> work;
  for (int action : robots_[r].reserved_for) {
    if (actions_[action].started) continue;
    const std::string why =
        fmt::format("it needs {} present, and {}, reserved for it, left the fleet",
                    fmt::join(actions_[action].action->present, ", "), scenario_.robots[r].name);
    work.emplace_back(action, why);  // and with it its binding group and successors
  }
  robots_[r].reserved_for.clear();
  propagate_impossible(std::move(work));
}

}  // namespace fleetplan::dispatcher::sim_detail
