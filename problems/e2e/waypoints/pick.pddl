; Waypoints (ROSPlan style): the arm picks the box lying at wp4, while a mobile robot inspects
; wp2 - two steps with no order between them, so two robots do them at once.
(define (problem waypoints-pick)
  (:domain waypoints)
  (:objects
    mobile_1 - mobile
    manipulator_1 - manipulator
    box - item
    wp0 wp1 wp2 wp3 wp4 wp5 - waypoint)
  (:init
    (object_at box wp4)
    (robot_at mobile_1 wp2)
    (localised mobile_1)
    (undocked mobile_1))
  (:goal (and (picked box) (inspected wp2))))
