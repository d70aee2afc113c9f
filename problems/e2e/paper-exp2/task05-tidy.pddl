; Experiment 2, task 5 (tidy up): an arm picks the toy lying at floor-5 and hands it over there;
; a mobile robot stows it in the storage bin-5.
(define (problem exp2-task05-tidy)
  (:domain service)
  (:objects
    manipulator_1 - manipulator
    mobile_1 - mobile
    toy5 - item
    floor-5 bin-5 - location)
  (:init
    (item-at toy5 floor-5)
    (handover floor-5 floor-5)
    (storage bin-5))
  (:goal (stored toy5 bin-5)))
