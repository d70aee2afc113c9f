// The engine's temporal demands part (temporal_demands.h).
#include "dispatcher/sim/temporal_demands.h"

#include <fmt/format.h>

#include <algorithm>

#include "dispatcher/sim/separation.h"

namespace fleetplan::dispatcher::sim_detail {

const TemporalDemands::ActionDemands& TemporalDemands::demands(int action) const {
  static const ActionDemands kNone;
  return action < static_cast<int>(actions_.size()) ? actions_[action] : kNone;
}

const std::vector<int>& TemporalDemands::reservations(int robot) const {
  static const std::vector<int> kNone;
  return robot < static_cast<int>(reserved_for_.size()) ? reserved_for_[robot] : kNone;
}

void TemporalDemands::index_task(int t) {
  const ActionGraph& graph = view_.scenario.tasks[t].graph;
  temporal_.resize(std::max<std::size_t>(temporal_.size(), t + 1));
  temporal_[t] = has_temporal_demands(graph);
  if (!temporal_[t]) return;
  actions_.resize(std::max(actions_.size(), view_.actions.size()));
  const PointOrder order(graph);
  const std::vector<int>& ids = view_.tasks[t].actions;
  for (const Separation& s : separations(graph, order)) {
    actions_[ids[s.first]].separated.emplace_back(ids[s.second], s.why);
    actions_[ids[s.second]].separated.emplace_back(ids[s.first], s.why);
  }
  const int n = static_cast<int>(graph.actions.size());
  for (int a = 0; a < n; ++a) {
    if (graph.actions[a].present.empty()) continue;
    ActionDemands& demands = actions_[ids[a]];
    for (const std::string& robot : graph.actions[a].present) {
      const int step = companion_step(graph, order, a, robot);
      if (step < 0) continue;  // the plan has no step of that robot before it (docs/temporal.md)
      demands.companions.push_back(ids[step]);
      actions_[ids[step]].reserves_for.push_back(ids[a]);
    }
    // What must start before the action ends: the reserved robot may still do it (else the
    // action could wait for its own present robot).
    for (int b = 0; b < n; ++b) {
      if (order.before(b, false, a, true)) demands.must_precede.push_back(ids[b]);
    }
  }
}

bool TemporalDemands::companions_present(int action) const {
  for (int step : demands(action).companions) {
    const ActionState& companion = view_.actions[step];
    if (companion.status != ActionStatus::kDone || companion.robot < 0) return false;
    const RobotRun& robot = view_.robots[companion.robot];
    if (robot.state != RobotState::kWaiting || robot.target != action) return false;
  }
  return true;
}

bool TemporalDemands::separation_blocks(int r, int rep) const {
  const std::vector<ActionState>& actions = view_.actions;
  if (!temporal(actions[rep].task)) return false;
  for (int member : actions[rep].group) {
    if (actions[member].status == ActionStatus::kDone) continue;
    for (const auto& [other, why] : demands(member).separated) {
      const ActionState& partner = actions[other];
      if (partner.status == ActionStatus::kHeld && partner.robot == r) return true;
      if (partner.status != ActionStatus::kOpen || partner.group_rep == rep) continue;
      // Taking this one would leave the partner nobody: r is the only robot that could do it.
      const std::vector<double>& can = actions[partner.group_rep].suitability;
      bool somebody_else = false;
      for (int k = 0; k < static_cast<int>(can.size()) && !somebody_else; ++k) {
        somebody_else = k != r && can[k] > 0;
      }
      if (!somebody_else) return true;
    }
  }
  return false;
}

std::string TemporalDemands::separation_conflict(int rep) const {
  const std::vector<ActionState>& actions = view_.actions;
  const ActionState& state = actions[rep];
  if (!temporal(state.task)) return {};
  for (int member : state.group) {
    if (actions[member].status == ActionStatus::kDone) continue;
    for (const auto& [other, why] : demands(member).separated) {
      const ActionState& partner = actions[other];
      if (partner.status == ActionStatus::kDone || partner.status == ActionStatus::kImpossible)
        continue;
      if (partner.group_rep == rep) {
        return fmt::format("{}: they need two robots, but binding group {} puts both on one", why,
                           state.action->binding_group);
      }
      if (partner.status != ActionStatus::kOpen) continue;
      // Two robots, one for each side: impossible only when a single robot can do either.
      const std::vector<double>& mine = state.suitability;
      const std::vector<double>& theirs = actions[partner.group_rep].suitability;
      std::vector<int> able;
      for (int r = 0; r < static_cast<int>(view_.robots.size()); ++r) {
        const bool a = r < static_cast<int>(mine.size()) && mine[r] > 0;
        const bool b = r < static_cast<int>(theirs.size()) && theirs[r] > 0;
        if (a || b) able.push_back(r);
      }
      if (able.size() == 1) {
        return fmt::format("{}: they need two robots, and only {} can do either", why,
                           view_.scenario.robots[able.front()].name);
      }
    }
  }
  return {};
}

TemporalDemands::Impossible TemporalDemands::unsatisfiable(const std::vector<int>& reps) const {
  Impossible out;
  for (int rep : reps) {
    const ActionState& state = view_.actions[rep];
    if (state.status != ActionStatus::kOpen || state.group_rep != rep) continue;
    const std::string why = separation_conflict(rep);
    if (why.empty()) continue;
    for (int member : state.group) out.emplace_back(member, why);
  }
  return out;
}

std::string TemporalDemands::never_assigned_reason(int action) const {
  const auto& separated = demands(action).separated;
  if (separated.empty()) return {};
  return fmt::format(
      "never assigned: it must be on another robot than {} ({}), and no other robot took it",
      view_.actions[separated.front().first].action->name, separated.front().second);
}

std::vector<int> TemporalDemands::release_reservations(int action) {
  std::vector<int> freed;
  for (int r = 0; r < static_cast<int>(reserved_for_.size()); ++r) {
    std::vector<int>& reserved = reserved_for_[r];
    const auto it = std::find(reserved.begin(), reserved.end(), action);
    if (it == reserved.end()) continue;
    reserved.erase(it);
    freed.push_back(r);
  }
  return freed;
}

void TemporalDemands::reserve(int r, int step) {
  for (int action : demands(step).reserves_for) {
    const ActionStatus status = view_.actions[action].status;
    if (status == ActionStatus::kDone || status == ActionStatus::kImpossible) continue;
    reserved_for_.resize(std::max<std::size_t>(reserved_for_.size(), r + 1));
    std::vector<int>& reserved = reserved_for_[r];
    if (std::find(reserved.begin(), reserved.end(), action) == reserved.end())
      reserved.push_back(action);
  }
}

void TemporalDemands::forget_robot(int robot) {
  if (robot < static_cast<int>(reserved_for_.size())) reserved_for_[robot].clear();
}

int TemporalDemands::reserved_target(int robot) const {
  const std::vector<int>& reserved = reservations(robot);
  return reserved.empty() ? -1 : reserved.front();
}

bool TemporalDemands::reserved_for(int robot, int action) const {
  const std::vector<int>& reserved = reservations(robot);
  return std::find(reserved.begin(), reserved.end(), action) != reserved.end();
}

bool TemporalDemands::reserved_may_do(int robot, int action) const {
  const std::vector<int>& reserved = reservations(robot);
  return std::any_of(reserved.begin(), reserved.end(), [&](int held_for) {
    const std::vector<int>& before = demands(held_for).must_precede;
    return std::find(before.begin(), before.end(), action) != before.end();
  });
}

TemporalDemands::Impossible TemporalDemands::drop_reservations(int r) {
  Impossible work;
  if (view_.may_serve(r) || !reserved(r)) return work;
  for (int action : reserved_for_[r]) {
    if (view_.actions[action].started) continue;
    const std::string why = fmt::format(
        "it needs {} present, and {}, reserved for it, left the fleet",
        fmt::join(view_.actions[action].action->present, ", "), view_.scenario.robots[r].name);
    work.emplace_back(action, why);  // and with it its binding group and successors
  }
  reserved_for_[r].clear();
  return work;
}

void TemporalDemands::pin_reserved(std::vector<char>& pinned) const {
  for (const std::vector<int>& reserved : reserved_for_) {
    for (int action : reserved) pinned[action] = 1;
  }
}

void TemporalDemands::renumber(const Renumbering& numbers) {
  numbers.move_actions(actions_);
  for (ActionDemands& demands : actions_) {
    std::size_t out = 0;
    for (auto& [other, why] : demands.separated) {
      const int id = numbers.new_action(other);
      if (id >= 0) demands.separated[out++] = {id, std::move(why)};
    }
    demands.separated.resize(out);
    numbers.actions_in(demands.companions);
    numbers.actions_in(demands.reserves_for);
    numbers.actions_in(demands.must_precede);
  }
  for (std::vector<int>& reserved : reserved_for_) numbers.actions_in(reserved);
  numbers.move_tasks(temporal_);
}

}  // namespace fleetplan::dispatcher::sim_detail
