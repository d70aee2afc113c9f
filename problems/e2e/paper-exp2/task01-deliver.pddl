; Experiment 2, task 1 (deliver): an arm picks the can on shelf-1 and hands it over at dock-1;
; a mobile robot takes it to drop-1.
(define (problem exp2-task01-deliver)
  (:domain service)
  (:objects
    manipulator_1 - manipulator
    mobile_1 - mobile
    can1 - item
    shelf-1 dock-1 drop-1 - location)
  (:init
    (item-at can1 shelf-1)
    (handover shelf-1 dock-1))
  (:goal (delivered can1 drop-1)))
