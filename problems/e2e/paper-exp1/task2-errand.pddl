; Experiment 1, task 2 (the emergency): a mobile robot drives to the service point.
(define (problem exp1-task2-errand)
  (:domain factory)
  (:objects
    mobile_1 - mobile
    parked service_point - location)
  (:init (robot-at mobile_1 parked))
  (:goal (visited service_point)))
