# The paper's experiment 1 (section 6.1, the Gazebo factory) planned from PDDL: the fleet, the
# places and the timing of problems/dispatch/paper-exp1.yaml (read its header for what the paper
# gives and what was chosen), with both tasks given as problems in the factory domain
# (domains/factory, docs/domains.md) over placeholder robots.
#
# Task 1's plan is drive (to the conveyor), load (the arm puts the can on mobile_1), deliver; drive
# and deliver name the same placeholder mobile_1, so one TurtleBot must do both (a binding group),
# exactly the hand-written graph of paper-exp1.yaml. drive happens at its destination (?to), load
# where the arm picks (?at, the can), deliver where the robot is loaded (?from, the conveyor).
# Expected (paper): greedy sends TurtleBot #2 to the emergency; the auction gives it to the waiting
# TurtleBot #1, which comes back and finishes task 1.
name: paper-exp1-pddl
description: Paper experiment 1 (Gazebo factory) planned from PDDL - a delivery and an emergency errand
seed: 1
auction:
  epsilon: 0.1

pddl:
  domain: ../../domains/factory/domain.pddl
  planner: {search: lama-first, time_limit: 30}
  actions:
    drive: {capability: move, location: "?to", duration: 0.25}
    load: {capability: pick, duration: 1}
    deliver: {capability: move, duration: 1.5}

locations:
  conveyor: [0.5, 1.0]
  can-spot: [1.2, 1.8]
  service_point: [3.0, -1.0]

robots:
  - {name: turtlebot1, type: mobile, capabilities: {move: 0.9}, position: [-4, 0], speed: 10}
  - {name: turtlebot2, type: mobile, capabilities: {move: 0.9}, position: [-6, 1], speed: 10}
  - {name: ur5_1, type: manipulator, capabilities: {pick: 0.9}, position: [0.5, 1.8], speed: 0, reach: 0.85}
  - {name: ur5_2, type: manipulator, capabilities: {pick: 0.9}, position: [-7.8, -1.5], speed: 0, reach: 0.85}

tasks:
  - id: 1
    description: carry the can from the conveyor to its destination
    release: 0
    price_base: 10
    problem: paper-exp1/task1-carry-can.pddl
  - id: 2
    description: drive to the service point (emergency)
    release: 1.0
    priority: emergency
    price_base: 10
    problem: paper-exp1/task2-errand.pddl
    durations: {drive: 0.5}
