; The paper's factory (experiment 1, section 6.1, Gazebo): a mobile robot (TurtleBot2) drives to
; the conveyor, an arm (UR5) picks the can and puts it on the mobile robot, the mobile robot
; carries it to its destination; and errands where a mobile robot drives to a point.
;
; Robots are abstract types (docs/domains.md): a problem names placeholder robots (mobile_1,
; manipulator_1); a humanoid is both mobile and a manipulator (`either`). Mobile robots have a
; position in the plan, because the arm can load only a robot that stands at the loading spot;
; a placeholder starts at the location `parked` (wherever its physical robot happens to be),
; which is never a step's location (drive is located at its destination), so the scenario does
; not give it coordinates.
(define (domain factory)
  (:requirements :strips :typing)
  (:types
    robot location part - object
    mobile manipulator humanoid - robot)

  (:predicates
    (robot-at ?r - robot ?l - location)
    (part-at ?p - part ?l - location)
    (feeds ?at - location ?dock - location)  ; an arm picking at ?at reaches a robot docked at ?dock
    (on ?p - part ?r - robot)
    (visited ?l - location))

  ; Located at ?to (the scenario maps it so): the dispatcher's robot travels there.
  (:action drive
    :parameters (?r - (either mobile humanoid) ?from ?to - location)
    :precondition (robot-at ?r ?from)
    :effect (and (not (robot-at ?r ?from)) (robot-at ?r ?to) (visited ?to)))

  ; The arm ?a picks the part at ?at and puts it on the robot ?r docked at ?dock.
  (:action load
    :parameters (?a - (either manipulator humanoid) ?p - part ?at - location
                 ?r - (either mobile humanoid) ?dock - location)
    :precondition (and (part-at ?p ?at) (feeds ?at ?dock) (robot-at ?r ?dock))
    :effect (and (not (part-at ?p ?at)) (on ?p ?r)))

  ; Carry the part from ?from (where the robot was loaded) to ?to and unload it there.
  (:action deliver
    :parameters (?r - (either mobile humanoid) ?p - part ?from ?to - location)
    :precondition (and (on ?p ?r) (robot-at ?r ?from))
    :effect (and (not (on ?p ?r)) (part-at ?p ?to) (not (robot-at ?r ?from)) (robot-at ?r ?to))))
