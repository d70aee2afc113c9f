// Readable views of a GroundTask for assertions.
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <string>
#include <vector>

#include "planner/ground_task.h"

namespace fleetplan::planner::testing {

inline std::vector<std::string> operator_names(const GroundTask& t) {
  std::vector<std::string> names;
  for (const auto& op : t.operators) names.push_back(op.name);
  std::sort(names.begin(), names.end());
  return names;
}

inline std::vector<std::string> fact_names(const GroundTask& t) {
  std::vector<std::string> names;
  for (const auto& f : t.facts) names.push_back(f.name);
  std::sort(names.begin(), names.end());
  return names;
}

// "(at a) (not (at b))", positive facts first, each sorted by name.
inline std::string render(const GroundTask& t, const Condition& c) {
  std::vector<std::string> pos, neg;
  for (FactId f : c.pos) pos.push_back(t.facts[f].name);
  for (FactId f : c.neg) neg.push_back(fmt::format("(not {})", t.facts[f].name));
  std::sort(pos.begin(), pos.end());
  std::sort(neg.begin(), neg.end());
  std::string s;
  for (const auto* list : {&pos, &neg}) {
    for (const auto& x : *list) s += s.empty() ? x : fmt::format(" {}", x);
  }
  return s;
}

// Effects as sorted strings: "+(at b)", "-(at a)", "+(lit r) when (on s)".
inline std::vector<std::string> effects(const GroundTask& t, const GroundOperator& op) {
  std::vector<std::string> out;
  for (const auto& e : op.effects) {
    std::string s = fmt::format("{}{}", e.is_add ? "+" : "-", t.facts[e.fact].name);
    if (!e.condition.empty()) s += fmt::format(" when {}", render(t, e.condition));
    out.push_back(s);
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline const GroundOperator* find_operator(const GroundTask& t, const std::string& name) {
  for (const auto& op : t.operators) {
    if (op.name == name) return &op;
  }
  return nullptr;
}

inline std::vector<std::string> initial_state(const GroundTask& t) {
  std::vector<std::string> out;
  for (FactId f : t.initial_state) out.push_back(t.facts[f].name);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fleetplan::planner::testing
