# The paper's experiment 2 (section 6.2, table 2), as docs/method.md reads it.
#
# Given by the paper: the 10x10 map, the five robots and their positions, the ten tasks with
# their release clock times, needed capabilities, locations and durations. Chosen here (the paper
# does not state them), plausibly and so that the paper's situation arises - a mobile robot that
# waits beside a manipulator while the pick runs:
#   - speeds: TurtleBot2 1 map unit per minute, Fetch 0.8 (a heavier base);
#   - UR5 arms are fixed (speed 0) and reach 1.5 units around their base;
#   - suitabilities: specialists 0.9, the generalist Fetch 0.7 for both capabilities;
#   - price_base 20 for every task, so that eq. 9's value c * price_base - d stays positive for
#     every capable robot anywhere on the map (the largest distance is about 12.7 < 0.7 * 20);
#   - epsilon 0.1 < 1/n for n = 5 robots, as the paper suggests.
# Tasks with two capabilities ("deliver" 1 and 8, "place object" 3, "tidy" 5) are a pick, then
# a move that depends on it; the mobile robot doing the move waits at the move's location while
# the pick runs, and the move's duration covers carrying the object away. Table 2 gives a single
# location and duration for tasks 3 and 5: this file reads it as both actions happening there,
# each taking the listed time (the pick puts the object on the mobile robot, as for task 1).
# No UR5 reaches (9,8) or (1,4), so only the Fetch can pick for tasks 3 and 5.
# All tasks have the same (normal) priority, as in the paper.
name: paper-exp2
description: Paper experiment 2 (table 2) - ten tasks, two TurtleBot2, two UR5, one Fetch
start: "09:00"  # release times below are clock times; 09:01 is minute 1
seed: 1
auction:
  epsilon: 0.1

robots:
  - name: turtlebot1
    type: mobile
    capabilities: {move: 0.9}
    position: [7, 5]
    speed: 1
  - name: turtlebot2
    type: mobile
    capabilities: {move: 0.9}
    position: [4, 2]
    speed: 1
  - name: ur5_1
    type: manipulator
    capabilities: {pick: 0.9}
    position: [6, 10]
    speed: 0
    reach: 1.5
  - name: ur5_2
    type: manipulator
    capabilities: {pick: 0.9}
    position: [3, 1]
    speed: 0
    reach: 1.5
  - name: fetch
    type: mobile-manipulator
    capabilities: {move: 0.7, pick: 0.7}
    position: [1, 8]
    speed: 0.8

tasks:
  - id: 1
    description: deliver
    release: "09:01"
    price_base: 20
    actions:
      - {name: pick, capability: pick, at: [5, 10], duration: 7, robot_type: manipulator}
      - {name: move, capability: move, at: [6, 9], duration: 4, robot_type: mobile, after: pick}
  - id: 2
    description: navigate
    release: "09:03"
    price_base: 20
    actions:
      - {name: move, capability: move, at: [8, 10], duration: 5, robot_type: mobile}
  - id: 3
    description: place object
    release: "09:03"
    price_base: 20
    actions:
      - {name: pick, capability: pick, at: [9, 8], duration: 4, robot_type: manipulator}
      - {name: move, capability: move, at: [9, 8], duration: 4, robot_type: mobile, after: pick}
  - id: 4
    description: patrol
    release: "09:04"
    price_base: 20
    actions:
      - {name: move, capability: move, at: [2, 7], duration: 4, robot_type: mobile}
  - id: 5
    description: tidy up
    release: "09:06"
    price_base: 20
    actions:
      - {name: pick, capability: pick, at: [1, 4], duration: 5, robot_type: manipulator}
      - {name: move, capability: move, at: [1, 4], duration: 5, robot_type: mobile, after: pick}
  - id: 6
    description: transport
    release: "09:07"
    price_base: 20
    actions:
      - {name: move, capability: move, at: [6, 4], duration: 4, robot_type: mobile}
  - id: 7
    description: navigate
    release: "09:10"
    price_base: 20
    actions:
      - {name: move, capability: move, at: [10, 4], duration: 5, robot_type: mobile}
  - id: 8
    description: deliver
    release: "09:11"
    price_base: 20
    actions:
      - {name: pick, capability: pick, at: [4, 1], duration: 7, robot_type: manipulator}
      - {name: move, capability: move, at: [3, 2], duration: 4, robot_type: mobile, after: pick}
  - id: 9
    description: patrol
    release: "09:12"
    price_base: 20
    actions:
      - {name: move, capability: move, at: [7, 2], duration: 7, robot_type: mobile}
  - id: 10
    description: transport
    release: "09:12"
    price_base: 20
    actions:
      - {name: move, capability: move, at: [9, 1], duration: 3, robot_type: mobile}
