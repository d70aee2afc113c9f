# One world for several tasks (docs/world.md): task `tray-a` carries the tray from the pharmacy to
# ward A; `tray-b`, released while `tray-a` is under way, asks for the tray in ward B. It is
# planned from the world as it will be once the tasks in flight are done - the tray in ward A -
# so its load happens in ward A (by the arm there), and only once `tray-a` has unloaded it
# there (an ordering across the two tasks). `gauze-b` shares nothing with them and runs beside.
# Planned from the scenario's fixed init instead, `tray-b` would load the tray at the pharmacy,
# where it no longer is; the execution check after the run would report that step.
name: hospital-world
description: Deliveries in a hospital - a later task planned from the world the earlier one leaves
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
