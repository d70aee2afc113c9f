; A hospital's deliveries (docs/world.md): a fixed arm loads an item onto a mobile robot, which
; drives it to a ward and unloads it there. The items stay where they were delivered, so a later
; task starts from where the earlier ones left them - the world is shared between tasks.
;
; Robots are abstract types (docs/domains.md): a problem names placeholder robots (mobile_1,
; arm_1). The plan does not say where an arm stands: the dispatcher gives a load to an arm within
; reach of the item's location. A mobile placeholder starts at `parked` (wherever its physical robot
; is), never a step's location (drive happens at its destination), so it has no coordinates.
(define (domain hospital)
  (:requirements :strips :typing)
  (:types
    robot location item - object
    mobile arm - robot)

  (:predicates
    (robot-at ?r - mobile ?l - location)
    (item-at ?i - item ?l - location)
    (on ?i - item ?r - mobile)
    (delivered ?i - item ?l - location))

  ; Located at ?to (the scenario maps it so): the dispatcher's robot travels there.
  (:action drive
    :parameters (?r - mobile ?from ?to - location)
    :precondition (robot-at ?r ?from)
    :effect (and (not (robot-at ?r ?from)) (robot-at ?r ?to)))

  ; The arm ?a puts the item at ?l on the mobile robot ?r standing there.
  (:action load
    :parameters (?a - arm ?i - item ?l - location ?r - mobile)
    :precondition (and (item-at ?i ?l) (robot-at ?r ?l))
    :effect (and (not (item-at ?i ?l)) (on ?i ?r)))

  (:action unload
    :parameters (?r - mobile ?i - item ?l - location)
    :precondition (and (on ?i ?r) (robot-at ?r ?l))
    :effect (and (not (on ?i ?r)) (item-at ?i ?l) (delivered ?i ?l))))
