// Robot faults' own state, a part of the engine (engine.h): per robot the scenario `recover` and
// `join` events still to come (a robot out of service with one to come may still serve), and per
// action the partly done work a robot that went out of service keeps, with the execute bars of
// the attempts so far (docs/reliability.md). The engine's fault handling (faults.cc: out of
// service and back, fleet events) keeps it up to date and acts on what it answers.
#pragma once

#include <limits>
#include <vector>

#include "dispatcher/sim/renumbering.h"

namespace fleetplan::dispatcher::sim_detail {

class Faults {
 public:
  // Returns to come (scenario `recover`/`join` events queued).
  void expect_return(int robot);
  void returned(int robot);      // one came (never below none)
  void forget_robot(int robot);  // it joins again afresh (live mode): none is to come
  bool returning(int robot) const {
    return robot < static_cast<int>(returns_.size()) && returns_[robot] > 0;
  }

  // Partly done work. Robot r went out of service with `remaining` minutes of the action left:
  // if r starts it again it resumes with that.
  void keep(int action, int robot, double remaining);
  void drop(int action, int robot);        // r left for good: what it kept of the action goes
  void executed(int action, int segment);  // an execute bar (result index) of the attempt
  // An attempt at the action by `robot` begins (not the end of a preemption): it resumes the
  // work it kept, or it starts afresh and the bars of the attempts before are lost work.
  struct Attempt {
    bool resumes = false;
    double remaining = 0;   // if it resumes
    std::vector<int> lost;  // bars of earlier attempts (now aborted)
  };
  Attempt begin(int action, int robot);
  // The run ends with the action not done: the bars of its attempts are lost work.
  std::vector<int> lost(int action);

  // Compaction (compaction.cc): the first bar an action's attempts still count on (max int:
  // none); the bars before `folded` gone from the result; the actions numbered anew.
  int first_bar() const;
  void bars_folded(int folded);
  void renumber(const Renumbering& numbers) { numbers.move_actions(partials_); }
  // The snapshot of a live run (engine_snapshot.cc).
  template <class Archive>
  void serialize(Archive& archive, unsigned version);

 private:
  struct Partial {
    int robot = -1;  // whose partly done work is kept (-1: nobody's)
    double remaining = 0;
    std::vector<int> segments;  // execute bars of the attempts so far
  };
  Partial& partial(int action);

  std::vector<int> returns_;       // per robot
  std::vector<Partial> partials_;  // per global action id (ids past the end: nothing kept)
};

}  // namespace fleetplan::dispatcher::sim_detail
