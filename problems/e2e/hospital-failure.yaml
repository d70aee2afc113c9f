# The hospital deliveries of hospital-world.yaml (docs/world.md) with a failure: tray-a's load slips
# at minute 4.5 while the arm at the pharmacy executes it. Its effects do not happen - the tray is
# still at the pharmacy - so tray-a is planned again from the world as it is (its steps not
# started are replaced; the robot that played its mobile_1 goes on with the new steps), and
# tray-b, whose plan counted on tray-a's unload in ward A, is planned again too. Every task is
# done and the execution check passes.
name: hospital-failure
description: The hospital deliveries with a failed load - the tray task planned again from the world, the task that counted on it too
seed: 1
auction:
  epsilon: 0.1

pddl:
  domain: ../../domains/hospital/domain.pddl
  planner: {search: lama-first, time_limit: 30}
  actions:
    drive: {capability: move, location: "?to", duration: 0.25}
    load: {capability: pick, duration: 1}
    unload: {capability: move, duration: 1}
  objects: "pharmacy ward-a ward-b parked - location tray gauze - item"
  init: "(item-at tray pharmacy) (item-at gauze pharmacy)"
  placeholder_init:
    mobile: "(robot-at {name} parked)"

locations:
  pharmacy: [0, 0]
  ward-a: [10, 0]
  ward-b: [10, 8]

robots:
  - {name: arm-pharmacy, type: arm, capabilities: {pick: 0.9}, position: [0, 0], speed: 0, reach: 0.5}
  - {name: arm-ward-a, type: arm, capabilities: {pick: 0.9}, position: [10, 0], speed: 0, reach: 0.5}
  - {name: cart1, type: mobile, capabilities: {move: 0.9}, position: [0, 4], speed: 1}
  - {name: cart2, type: mobile, capabilities: {move: 0.9}, position: [2, 6], speed: 1}

tasks:
  - {id: tray-a, description: the tray from the pharmacy to ward A, release: 0,
     goal: "(delivered tray ward-a)"}
  - {id: tray-b, description: the tray on to ward B, release: 3,
     goal: "(delivered tray ward-b)"}
  - {id: gauze-b, description: gauze from the pharmacy to ward B, release: 3,
     goal: "(delivered gauze ward-b)"}

events:
  - {time: 4.5, task: tray-a, action: load, kind: action_failed, reason: the tray slipped}
