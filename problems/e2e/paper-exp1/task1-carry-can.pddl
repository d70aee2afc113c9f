; Experiment 1, task 1: a mobile robot drives to the conveyor, the arm picks the can and puts it
; on the robot, the robot carries it to its destination. Both mobile steps name mobile_1: one
; physical robot must do them (a binding group).
(define (problem exp1-task1-carry-can)
  (:domain factory)
  (:objects
    mobile_1 - mobile
    manipulator_1 - manipulator
    can - part
    parked conveyor can-spot destination - location)
  (:init
    (robot-at mobile_1 parked)
    (part-at can can-spot)
    (feeds can-spot conveyor))
  (:goal (part-at can destination)))
