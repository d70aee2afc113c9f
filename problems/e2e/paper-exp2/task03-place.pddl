; Experiment 2, task 3 (place object): an arm picks the cup at table-3 and hands it over there;
; a mobile robot puts it in its place spot-3.
(define (problem exp2-task03-place)
  (:domain service)
  (:objects
    manipulator_1 - manipulator
    mobile_1 - mobile
    cup3 - item
    table-3 spot-3 - location)
  (:init
    (item-at cup3 table-3)
    (handover table-3 table-3))
  (:goal (placed cup3 spot-3)))
