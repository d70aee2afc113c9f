// The new numbers of tasks and actions after a live session's compaction (compaction.cc,
// docs/live.md "Compaction"): the finished tasks leave, the others keep their order, so every
// comparison of two numbers the engine and its parts make comes out as before.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace fleetplan::dispatcher::sim_detail {

struct Renumbering {
  std::vector<int> task;    // old task index -> new, -1: it left
  std::vector<int> action;  // old global action id -> new, -1: it left

  int new_task(int old) const { return old < 0 ? old : task[old]; }
  int new_action(int old) const { return old < 0 ? old : action[old]; }

  // Each id of `ids` renumbered; those that left are dropped.
  void actions_in(std::vector<int>& ids) const { keep_renumbered(ids, action); }
  void tasks_in(std::vector<int>& ids) const { keep_renumbered(ids, task); }

  // `per_action`, indexed by old action id (it may be shorter than the old numbering), indexed
  // by the new ids: the entries of actions that left are dropped, the others move down.
  template <class T>
  void move_actions(std::vector<T>& per_action) const {
    move_entries(per_action, action);
  }
  template <class T>
  void move_tasks(std::vector<T>& per_task) const {
    move_entries(per_task, task);
  }

 private:
  static void keep_renumbered(std::vector<int>& ids, const std::vector<int>& map) {
    std::size_t out = 0;
    for (int id : ids) {
      if (map[id] >= 0) ids[out++] = map[id];
    }
    ids.resize(out);
  }
  template <class T>
  static void move_entries(std::vector<T>& v, const std::vector<int>& map) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i < map.size() && map[i] < 0) continue;
      if (out != i) v[out] = std::move(v[i]);
      ++out;
    }
    v.resize(out);
  }
};

}  // namespace fleetplan::dispatcher::sim_detail
