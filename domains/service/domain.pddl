; The service robots of the paper's experiment 2 (section 6.2): the task kinds deliver, navigate,
; place, inspect, tidy and transport over abstract robot types (docs/domains.md).
;
; Robots are abstract types, never instances: a problem names placeholder robots (mobile_1,
; manipulator_1) for the roles its plan needs, and the dispatcher binds each step to a physical
; robot of the fleet. A humanoid is both mobile and a manipulator: every action that a mobile
; robot (or a manipulator) can do accepts `(either mobile humanoid)` (or `(either manipulator
; humanoid)`).
;
; Where robots stand is not modelled: travel is the dispatcher's business (it knows the map and
; the fleet). A step's location is the place where its robot must be to do it; the dispatcher
; reads it from the step's first location argument.
(define (domain service)
  (:requirements :strips :typing)
  (:types
    robot location item - object
    mobile manipulator humanoid - robot)

  (:predicates
    (item-at ?i - item ?l - location)           ; lying where an arm can pick it
    (handover ?at - location ?dock - location)  ; an arm working at ?at hands over at ?dock
    (ready ?i - item ?l - location)             ; handed over at ?l, for a mobile robot to take
    (storage ?l - location)                     ; where tidied things go
    (delivered ?i - item ?l - location)
    (placed ?i - item ?l - location)
    (stored ?i - item ?l - location)
    (visited ?l - location)
    (inspected ?l - location))

  ; An arm picks the item at ?at and hands it over at ?dock (onto the mobile robot waiting there).
  (:action pick
    :parameters (?r - (either manipulator humanoid) ?i - item ?at ?dock - location)
    :precondition (and (item-at ?i ?at) (handover ?at ?dock))
    :effect (and (not (item-at ?i ?at)) (ready ?i ?dock)))

  ; Deliver / transport: take the item handed over at ?from to ?to. The robot works at ?from
  ; (where it is loaded); the duration covers the drive to ?to.
  (:action carry
    :parameters (?r - (either mobile humanoid) ?i - item ?from ?to - location)
    :precondition (ready ?i ?from)
    :effect (and (not (ready ?i ?from)) (delivered ?i ?to)))

  ; Place an object: put the item handed over at ?from in its place ?to.
  (:action place
    :parameters (?r - (either mobile humanoid) ?i - item ?from ?to - location)
    :precondition (ready ?i ?from)
    :effect (and (not (ready ?i ?from)) (placed ?i ?to)))

  ; Tidy up: put the item handed over at ?from away in a storage place.
  (:action stow
    :parameters (?r - (either mobile humanoid) ?i - item ?from ?to - location)
    :precondition (and (ready ?i ?from) (storage ?to))
    :effect (and (not (ready ?i ?from)) (stored ?i ?to)))

  ; Navigate: be at ?l (and do whatever the task wants there).
  (:action goto
    :parameters (?r - (either mobile humanoid) ?l - location)
    :precondition (and)
    :effect (visited ?l))

  ; Inspect (patrol): look around ?l.
  (:action inspect
    :parameters (?r - (either mobile humanoid) ?l - location)
    :precondition (and)
    :effect (inspected ?l)))
