# A ROSPlan-style waypoint scenario (domains/waypoints, docs/domains.md) on a road map: the
# robots move along the map's edges (shortest paths), and the PDDL waypoint objects are the
# map's waypoints. Not from the paper; it shows plans of many steps per robot (a binding group
# of seven steps) and independent steps of one task done by two robots at once.
# Chosen: TurtleBots at 1 unit per minute, a fixed arm at wp4; docking 1 min, undocking 0.5,
# localising 0.5, inspecting 1, passing a waypoint 0 (travel is the dispatcher's), picking 2.
name: waypoints-patrol
description: ROSPlan-style patrol and pick on a road map of six waypoints
seed: 1
auction:
  epsilon: 0.1

pddl:
  domain: ../../domains/waypoints/domain.pddl
  # Tasks this small are planned optimally (lama-first's patrol passes wp0 once more).
  planner: {search: astar-lmcut, time_limit: 30}
  actions:
    goto_waypoint: {capability: move, location: "?to", duration: 0}
    undock: {capability: move, duration: 0.5}
    dock: {capability: move, duration: 1}
    localise: {capability: move, duration: 0.5}
    inspect_waypoint: {capability: move, duration: 1}
    pick_object: {capability: pick, duration: 2}

map:
  waypoints:
    - {name: wp0, x: 0, y: 0}
    - {name: wp1, x: 4, y: 0}
    - {name: wp2, x: 8, y: 0}
    - {name: wp3, x: 8, y: 4}
    - {name: wp4, x: 4, y: 4}
    - {name: wp5, x: 0, y: 4}
  edges:
    - {from: wp0, to: wp1}
    - {from: wp1, to: wp2}
    - {from: wp2, to: wp3}
    - {from: wp3, to: wp4}
    - {from: wp4, to: wp5}
    - {from: wp5, to: wp0}
    - {from: wp1, to: wp4}

robots:
  - {name: turtlebot1, type: mobile, capabilities: {move: 0.9}, position: wp0, speed: 1}
  - {name: turtlebot2, type: mobile, capabilities: {move: 0.9}, position: wp2, speed: 1}
  - {name: arm, type: manipulator, capabilities: {pick: 0.9}, position: wp4, speed: 0, reach: 0.5}

tasks:
  - {id: patrol, description: inspect wp3 and come back to the dock, release: 0, price_base: 30,
     problem: waypoints/patrol.pddl}
  - {id: pick, description: pick the box at wp4 and look at wp2, release: 2, price_base: 30,
     problem: waypoints/pick.pddl}
