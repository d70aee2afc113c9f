# The paper's experiment 1 (section 6.1, the Gazebo factory), as docs/method.md reads it.
#
# Given by the paper: TurtleBot2 #1 at (-4, 0), #2 at (-6, 1), UR5 #1 at (0.5, 1.8), UR5 #2 at
# (-7.8, -1.5), the can at (1.2, 1.8); task 1 (normal) = a TurtleBot drives to the conveyor, a
# UR5 picks the can and puts it on the TurtleBot, the same TurtleBot carries it away; task 2
# (emergency) = a TurtleBot drives to a point, released while task 1 runs.
# Chosen here (units are metres and minutes):
#   - conveyor: the TurtleBot's loading spot beside the conveyor, in front of UR5 #1;
#     service_point: where task 2 triggers its service, nearer the conveyor than TurtleBot #2;
#   - TurtleBot2 speed 10 m/min (about 0.17 m/s, a cautious indoor speed); the UR5s are fixed
#     and reach 0.85 m (the UR5's working radius), so only UR5 #1 reaches the can;
#   - durations: docking at the conveyor 0.25 min, the pick-and-place 1 min, carrying the can to
#     its destination and unloading 1.5 min, the service at the point 0.5 min;
#   - the carry action is located at the conveyor: that is where the TurtleBot waits while the
#     UR5 picks (docs/method.md: the mobile robot waits at the move's location), and its duration
#     covers the drive to the destination; `approach` and `carry` share binding group `carrier`
#     so one TurtleBot does both;
#   - task 2 is released at minute 1.0, while UR5 #1 is picking (TurtleBot #1 docks at about
#     minute 0.71 and the pick ends at about 1.71), so TurtleBot #1 is waiting at the conveyor;
#   - suitabilities 0.9, price_base 10; epsilon 0.1 < 1/n for n = 4 robots.
# Expected (paper): greedy gives task 2 to TurtleBot #2 (TurtleBot #1 is locked while it waits);
# the auction gives it to the waiting TurtleBot #1 (eq. 9: 0.9 * 10 * 2 - 3.2 = 14.8 against
# 18 - 9.2 = 8.8 for TurtleBot #2), which then returns and finishes task 1.
name: paper-exp1
description: Paper experiment 1 (Gazebo factory) - a normal delivery and an emergency errand
seed: 1
auction:
  epsilon: 0.1

locations:
  conveyor: [0.5, 1.0]
  can: [1.2, 1.8]
  service_point: [3.0, -1.0]

robots:
  - name: turtlebot1
    type: mobile
    capabilities: {move: 0.9}
    position: [-4, 0]
    speed: 10
  - name: turtlebot2
    type: mobile
    capabilities: {move: 0.9}
    position: [-6, 1]
    speed: 10
  - name: ur5_1
    type: manipulator
    capabilities: {pick: 0.9}
    position: [0.5, 1.8]
    speed: 0
    reach: 0.85
  - name: ur5_2
    type: manipulator
    capabilities: {pick: 0.9}
    position: [-7.8, -1.5]
    speed: 0
    reach: 0.85

tasks:
  - id: 1
    description: carry the can from the conveyor to its destination
    release: 0
    priority: normal
    price_base: 10
    actions:
      - name: approach
        capability: move
        at: conveyor
        duration: 0.25
        group: carrier
        robot_type: mobile
      - name: pick
        capability: pick
        at: can
        duration: 1
        robot_type: manipulator
        after: [approach]
      - name: carry
        capability: move
        at: conveyor
        duration: 1.5
        group: carrier
        robot_type: mobile
        after: [pick]
  - id: 2
    description: drive to the service point (emergency)
    release: 1.0
    priority: emergency
    price_base: 10
    actions:
      - name: go
        capability: move
        at: service_point
        duration: 0.5
        robot_type: mobile
