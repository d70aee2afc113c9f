# The temporal end-to-end scenario (docs/temporal.md): ROSPlan's IROS multi-robot delivery domain
# (durative actions, durations from (distance ?a ?b)) planned by the temporal planner inside each
# plan instance. Each durative step becomes an action with the plan's duration, except
# goto_waypoint, whose duration the scenario sets to 0: driving is the dispatcher's travel.
# Chosen: TurtleBots at 1 unit per minute on a map whose distances are the problem's.
name: iros-temporal
description: IROS delivery (temporal PDDL) - a machine, two robots, a delivery to wp3
seed: 1
auction:
  epsilon: 0.1

pddl:
  domain: ../../domains/rosplan-iros/domain.pddl
  planner: {time_limit: 30}
  actions:
    goto_waypoint: {capability: move, location: "?to", duration: 0}
    localise: {capability: move}
    dock: {capability: move}
    undock: {capability: move}
    switch_machine_on: {capability: move}
    wait_load_at_machine: {capability: move}
    wait_unload: {capability: move}
    ditch: {capability: move}

map:
  waypoints:
    - {name: wp0, x: 0, y: 0}
    - {name: wp3, x: 12, y: 0}
    - {name: machine0, x: 12, y: 13}
  edges:
    - {from: wp0, to: wp3}
    - {from: wp3, to: machine0}
    - {from: wp0, to: machine0}

robots:
  - {name: turtlebot1, type: mobile, capabilities: {move: 0.9}, position: wp0, speed: 1}
  - {name: turtlebot2, type: mobile, capabilities: {move: 0.9}, position: wp0, speed: 1}
  - {name: turtlebot3, type: mobile, capabilities: {move: 0.8}, position: wp3, speed: 1}

tasks:
  - {id: deliver, description: "switch machine0 on, load an order and deliver it to wp3",
     release: 0, price_base: 60, problem: iros/deliver.pddl}
  - {id: dock, description: "localise at wp3 and dock at wp0", release: 5, price_base: 40,
     problem: iros/dock.pddl}
