; Back to the dock in the IROS delivery domain: robot_1, lost at wp3, localises, drives to wp0
; and docks.
(define (problem iros-dock)
  (:domain robot_delivery)
  (:objects
    wp0 wp3 - waypoint
    machine0 - machine
    robot_1 - robot)
  (:init
    (robot_at robot_1 wp3) (undocked robot_1) (nocarrying_order robot_1)
    (dock_at wp0)
    (= (distance wp0 wp3) 12) (= (distance wp3 wp0) 12)
    (= (distance wp0 machine0) 24) (= (distance machine0 wp0) 24)
    (= (distance wp3 machine0) 13) (= (distance machine0 wp3) 13))
  (:goal (and (docked robot_1) (localised robot_1))))
