# The road map of waypoints-patrol.yaml with its tasks given as goals: fleetplan generates the
# placeholder robots from the fleet's types (mobile_1 for the TurtleBots, manipulator_1 for the
# arm; docs/end-to-end.md, "Placeholder robots") and their initial facts from
# `placeholder_init` - a mobile placeholder starts docked at wp0, as the TurtleBots' dock is.
# Not from the paper; it shows the generation and the init templates.
name: waypoints-goals
description: ROSPlan-style patrol and pick on a road map, tasks given as goals over generated placeholders
seed: 1
auction:
  epsilon: 0.1

pddl:
  domain: ../../domains/waypoints/domain.pddl
  planner: {search: lama-first, time_limit: 30}
  actions:
    goto_waypoint: {capability: move, location: "?to", duration: 0}
    undock: {capability: move, duration: 0.5}
    dock: {capability: move, duration: 1}
    localise: {capability: move, duration: 0.5}
    inspect_waypoint: {capability: move, duration: 1}
    pick_object: {capability: pick, duration: 2}
  objects: "wp0 wp1 wp2 wp3 wp4 wp5 - waypoint box - item"
  init: "(dock_at wp0) (object_at box wp4)"
  placeholder_init:
    mobile: "(robot_at {name} wp0) (docked {name})"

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
  - {name: turtlebot2, type: mobile, capabilities: {move: 0.9}, position: wp0, speed: 1}
  - {name: arm, type: manipulator, capabilities: {pick: 0.9}, position: wp4, speed: 0, reach: 0.5}

tasks:
  - {id: patrol, description: inspect wp3 and pass wp5, release: 0, price_base: 30,
     goal: "(and (inspected wp3) (visited wp5))"}
  - {id: pick, description: pick the box at wp4, release: 2, price_base: 30,
     goal: "(picked box)"}
