# The paper's experiment 1 (problems/dispatch/paper-exp1.yaml, whose comments explain the
# numbers) with robot faults (docs/reliability.md): under the auction TurtleBot #1 takes the
# emergency errand while it waits at the conveyor, comes back and carries the can - and fails at
# minute 2.5, in the middle of the carry. TurtleBot #2 failed at minute 2 and is still out of
# service, so the carry waits; TurtleBot #1 recovers at minute 3, wins the carry back and
# resumes it with the time that was left. UR5 #2 leaves at minute 0.5 (it could not reach the
# can anyway). Under greedy TurtleBot #2 has the errand and the fault interrupts it instead.
name: paper-exp1-faults
description: Paper experiment 1 with robot faults - TurtleBot #1 fails while it carries the can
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

events:
  - {time: 0.5, robot: ur5_2, kind: leave, reason: maintenance}
  - {time: 2, robot: turtlebot2, kind: fail, reason: battery low}
  - {time: 2.5, robot: turtlebot1, kind: fail, reason: wheel slip}
  - {time: 3, robot: turtlebot1, kind: recover}
  - {time: 6, robot: turtlebot2, kind: recover}
