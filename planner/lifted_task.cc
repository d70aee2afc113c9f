#include "planner/lifted_task.h"

#include <cctype>

#include <algorithm>

namespace fleetplan::planner {

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

namespace {
template <typename T>
int find_by_name(const std::vector<T>& items, const std::string& name) {
  auto it = std::find_if(items.begin(), items.end(), [&](const T& x) { return x.name == name; });
  return it == items.end() ? -1 : static_cast<int>(it - items.begin());
}
}  // namespace

int LiftedTask::find_type(const std::string& name) const { return find_by_name(types, name); }
int LiftedTask::find_object(const std::string& name) const { return find_by_name(objects, name); }
int LiftedTask::find_predicate(const std::string& name) const {
  return find_by_name(predicates, name);
}
int LiftedTask::find_function(const std::string& name) const {
  return find_by_name(functions, name);
}
int LiftedTask::find_action(const std::string& name) const { return find_by_name(actions, name); }

bool LiftedTask::is_subtype(int type, int ancestor) const {
  // Type hierarchies are shallow; a parent walk is cheaper than a closure table. The walk is
  // bounded by the number of types in case the front end let a cycle through.
  for (std::size_t steps = 0; type >= 0 && steps <= types.size(); ++steps) {
    if (type == ancestor) return true;
    type = types[type].parent;
  }
  return false;
}

bool LiftedTask::fits(int object_index, const std::vector<int>& union_of_types) const {
  const int t = objects[object_index].type;
  return std::any_of(union_of_types.begin(), union_of_types.end(),
                     [&](int u) { return is_subtype(t, u); });
}

void LiftedTask::index_objects_by_type() {
  objects_of_type.assign(types.size(), {});
  for (int o = 0; o < static_cast<int>(objects.size()); ++o) {
    for (int t = objects[o].type, steps = 0; t >= 0 && steps <= static_cast<int>(types.size());
         t = types[t].parent, ++steps) {
      objects_of_type[t].push_back(o);
    }
  }
}

std::string to_string(const LiftedTask& task, const GroundAtom& atom) {
  std::string s = "(" + task.predicates[atom.predicate].name;
  for (int a : atom.args) s += " " + task.objects[a].name;
  return s + ")";
}

}  // namespace fleetplan::planner
