# The paper's experiment 2 (section 6.2, table 2) planned from PDDL: the fleet, the map and the
# release times of problems/dispatch/paper-exp2.yaml (read its header for what the paper gives
# and what was chosen), but each task is a PDDL problem over abstract robots (mobile_1,
# manipulator_1) in the service domain (domains/service, docs/domains.md) that fleetplan plans
# when it is released; the plan becomes the task's action graph.
#
# Mapping: pick needs capability `pick`; everything a mobile robot does (carry, place, stow,
# goto, inspect) needs `move` - the fleet's TurtleBots and the Fetch drive past a place to
# inspect it. Each step happens at its first location argument: pick at the shelf (?at), carry /
# place / stow where the item is handed over (?from), goto / inspect at their place. Durations
# are table 2's, per task (`durations`), over the per-action defaults below.
# Tasks 2, 4, 7 and 9 are given as goals over the world in `pddl.objects` and the placeholder
# robots fleetplan generates from the fleet's types; the others as problem files in paper-exp2/. The action graphs are those of paper-exp2.yaml, so the dispatch
# results are the same (tests/app/e2e_test.cc checks it).
name: paper-exp2-pddl
description: Paper experiment 2 (table 2) planned from PDDL - ten tasks, two TurtleBot2, two UR5, one Fetch
start: "09:00"
seed: 1
auction:
  epsilon: 0.1

pddl:
  domain: ../../domains/service/domain.pddl
  # Successors in declaration order: of two equally good plans the one with the robot listed
  # first (mobile_1 before humanoid_1) wins, as the paper assigns goto and inspect to the
  # TurtleBots. lama-first breaks such ties by name, as Fast Downward does (humanoid_1 first).
  planner: {search: lama-first-id, time_limit: 30}
  actions:
    pick: {capability: pick, duration: 5}
    carry: {capability: move, duration: 4}
    place: {capability: move, duration: 4}
    stow: {capability: move, duration: 5}
    goto: {capability: move, duration: 5}
    inspect: {capability: move, duration: 4}
  # The world of the tasks given as a goal: the places. Its placeholder robots are generated
  # from the fleet's types (one each: mobile_1, manipulator_1, humanoid_1); the Fetch, a
  # mobile-manipulator, is the domain's humanoid (both mobile and a manipulator).
  fleet_types: {mobile-manipulator: humanoid}
  objects: "nav-2 patrol-4 nav-7 patrol-9 - location"

# PDDL location objects -> map coordinates (only the places where steps happen).
locations:
  shelf-1: [5, 10]
  dock-1: [6, 9]
  nav-2: [8, 10]
  table-3: [9, 8]
  patrol-4: [2, 7]
  floor-5: [1, 4]
  cart-6: [6, 4]
  nav-7: [10, 4]
  shelf-8: [4, 1]
  dock-8: [3, 2]
  patrol-9: [7, 2]
  cart-10: [9, 1]

robots:
  - {name: turtlebot1, type: mobile, capabilities: {move: 0.9}, position: [7, 5], speed: 1}
  - {name: turtlebot2, type: mobile, capabilities: {move: 0.9}, position: [4, 2], speed: 1}
  - {name: ur5_1, type: manipulator, capabilities: {pick: 0.9}, position: [6, 10], speed: 0, reach: 1.5}
  - {name: ur5_2, type: manipulator, capabilities: {pick: 0.9}, position: [3, 1], speed: 0, reach: 1.5}
  - {name: fetch, type: mobile-manipulator, capabilities: {move: 0.7, pick: 0.7}, position: [1, 8], speed: 0.8}

tasks:
  - {id: 1, description: deliver, release: "09:01", price_base: 20,
     problem: paper-exp2/task01-deliver.pddl, durations: {pick: 7, carry: 4}}
  - {id: 2, description: navigate, release: "09:03", price_base: 20,
     goal: "(visited nav-2)", durations: {goto: 5}}
  - {id: 3, description: place object, release: "09:03", price_base: 20,
     problem: paper-exp2/task03-place.pddl, durations: {pick: 4, place: 4}}
  - {id: 4, description: patrol, release: "09:04", price_base: 20,
     goal: "(inspected patrol-4)", durations: {inspect: 4}}
  - {id: 5, description: tidy up, release: "09:06", price_base: 20,
     problem: paper-exp2/task05-tidy.pddl, durations: {pick: 5, stow: 5}}
  - {id: 6, description: transport, release: "09:07", price_base: 20,
     problem: paper-exp2/task06-transport.pddl, durations: {carry: 4}}
  - {id: 7, description: navigate, release: "09:10", price_base: 20,
     goal: "(visited nav-7)", durations: {goto: 5}}
  - {id: 8, description: deliver, release: "09:11", price_base: 20,
     problem: paper-exp2/task08-deliver.pddl, durations: {pick: 7, carry: 4}}
  - {id: 9, description: patrol, release: "09:12", price_base: 20,
     goal: "(inspected patrol-9)", durations: {inspect: 7}}
  - {id: 10, description: transport, release: "09:12", price_base: 20,
     problem: paper-exp2/task10-transport.pddl, durations: {carry: 3}}
