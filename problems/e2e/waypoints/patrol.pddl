; Waypoints (ROSPlan style): a docked mobile robot undocks, localises, inspects wp3, passes wp5
; and docks again. Every step names mobile_1: one physical robot does the whole patrol.
(define (problem waypoints-patrol)
  (:domain waypoints)
  (:objects
    mobile_1 - mobile
    wp0 wp1 wp2 wp3 wp4 wp5 - waypoint)
  (:init
    (dock_at wp0)
    (robot_at mobile_1 wp0)
    (docked mobile_1))
  (:goal (and (inspected wp3) (visited wp5) (docked mobile_1))))
