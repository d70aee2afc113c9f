// Small tasks shared by the grounder tests.
#pragma once

#include "tests/planner/task_builder.h"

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


// Blocksworld over the given blocks, all on the table and clear, the hand empty; no goal.
inline TaskBuilder blocks(const std::vector<std::string>& names) {
  TaskBuilder b;
  b.objects("object", names);
  for (const char* p : {"holding", "clear", "ontable"}) b.predicate(p, {"object"});
  b.predicate("on", {"object", "object"});
  b.predicate("handempty", {});
  auto x = b.var("?x", 0), y = b.var("?y", 1);
  b.action("pick-up", {x},
           conj({b.atom("clear", {v(x)}), b.atom("ontable", {v(x)}), b.atom("handempty", {})}),
           {b.del("clear", {v(x)}), b.del("ontable", {v(x)}), b.del("handempty", {}),
            b.add("holding", {v(x)})});
  b.action("put-down", {x}, b.atom("holding", {v(x)}),
           {b.del("holding", {v(x)}), b.add("clear", {v(x)}), b.add("handempty", {}),
            b.add("ontable", {v(x)})});
  b.action("stack", {x, y}, conj({b.atom("holding", {v(x)}), b.atom("clear", {v(y)})}),
           {b.del("holding", {v(x)}), b.del("clear", {v(y)}), b.add("clear", {v(x)}),
            b.add("handempty", {}), b.add("on", {v(x), v(y)})});
  b.action("unstack", {x, y},
           conj({b.atom("on", {v(x), v(y)}), b.atom("clear", {v(x)}), b.atom("handempty", {})}),
           {b.add("holding", {v(x)}), b.add("clear", {v(y)}), b.del("clear", {v(x)}),
            b.del("handempty", {}), b.del("on", {v(x), v(y)})});
  for (const auto& n : names) {
    b.init("clear", {n});
    b.init("ontable", {n});
  }
  b.init("handempty", {});
  return b;
}
}  // namespace fleetplan::planner::testing
