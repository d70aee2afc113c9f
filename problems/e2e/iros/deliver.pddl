; ROSPlan's IROS delivery domain (domains/rosplan-iros), small: robot_1 switches machine0 on, and
; while robot_2 stands by at the machine (wait_load_at_machine needs both there, over all) the
; order is loaded onto robot_1, which takes it to wp3. Durations come from the plan: (distance)
; for driving, 5 / 15 / 15 for switching, loading and unloading.
(define (problem iros-deliver)
  (:domain robot_delivery)
  (:objects
    wp0 wp3 - waypoint
    machine0 - machine
    robot_1 robot_2 - robot)
  (:init
    (robot_at robot_1 wp0) (undocked robot_1) (localised robot_1) (nocarrying_order robot_1)
    (robot_at robot_2 wp0) (undocked robot_2) (localised robot_2) (nocarrying_order robot_2)
    (machine_off machine0)
    (delivery_destination wp3)
    (= (distance wp0 wp3) 12) (= (distance wp3 wp0) 12)
    (= (distance wp0 machine0) 24) (= (distance machine0 wp0) 24)
    (= (distance wp3 machine0) 13) (= (distance machine0 wp3) 13))
  (:goal (order_delivered wp3))
  (:metric minimize (total-time)))
