; Experiment 2, task 8 (deliver): an arm picks the box on shelf-8 and hands it over at dock-8;
; a mobile robot takes it to drop-8.
(define (problem exp2-task08-deliver)
  (:domain service)
  (:objects
    manipulator_1 - manipulator
    mobile_1 - mobile
    box8 - item
    shelf-8 dock-8 drop-8 - location)
  (:init
    (item-at box8 shelf-8)
    (handover shelf-8 dock-8))
  (:goal (delivered box8 drop-8)))
