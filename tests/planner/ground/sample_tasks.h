// Small tasks shared by the grounder tests.
#pragma once

#include "tests/planner/ground/task_builder.h"

namespace fleetplan::planner::testing {

// Trucks drive along static roads; painting is possible anywhere but only (painted b) matters.
inline TaskBuilder road_task() {
  TaskBuilder b;
  b.type("location");
  b.type("truck");
  b.objects("location", {"a", "b", "c"});
  b.objects("truck", {"t1", "t2"});
  b.predicate("at", {"truck", "location"});
  b.predicate("road", {"location", "location"});
  b.predicate("painted", {"location"});
  auto t = b.var("?t", 0, "truck");
  auto from = b.var("?from", 1, "location");
  auto to = b.var("?to", 2, "location");
  b.action("drive", {t, from, to},
           conj({b.atom("at", {v(t), v(from)}), b.atom("road", {v(from), v(to)})}),
           {b.del("at", {v(t), v(from)}), b.add("at", {v(t), v(to)})});
  auto l = b.var("?l", 0, "location");
  b.action("paint", {l}, conj({}), {b.add("painted", {v(l)})});
  b.init("at", {"t1", "a"});
  b.init("road", {"a", "b"});
  b.init("road", {"b", "c"});
  b.goal(conj({b.atom("at", {b.obj("t1"), b.obj("c")}), b.atom("painted", {b.obj("b")})}));
  return b;
}

inline TaskBuilder cost_task(double ab, double bc) {
  TaskBuilder b = road_task();
  b.function("road-length", 2);
  b.function("total-cost", 0);
  NumericExpression e;
  e.kind = NumericExpression::Kind::kFunction;
  e.function = b.raw().find_function("road-length");
  e.args = {Term::variable(1), Term::variable(2)};
  b.raw().actions[0].cost = e;
  b.value("road-length", {"a", "b"}, ab);
  b.value("road-length", {"b", "c"}, bc);
  b.use_costs();
  return b;
}

}  // namespace fleetplan::planner::testing
