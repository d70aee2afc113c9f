# The fleet of the paper's experiment 1 for `fleetplan serve` (docs/live.md): the robots and
# named places of problems/dispatch/paper-exp1.yaml, without tasks - they arrive as events
# (paper-exp1-session.jsonl is the scripted session the tests replay).
name: paper-exp1-live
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
