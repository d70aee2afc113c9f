; The consumer's bundled task: one mobile manipulator fetches an item to the bench.
(define (domain fetch)
  (:requirements :strips :typing)
  (:types place item)
  (:predicates (robot-at ?p - place) (at ?i - item ?p - place) (holding ?i - item) (hand-free))
  (:action move
    :parameters (?from ?to - place)
    :precondition (robot-at ?from)
    :effect (and (not (robot-at ?from)) (robot-at ?to)))
  (:action pick
    :parameters (?i - item ?p - place)
    :precondition (and (robot-at ?p) (at ?i ?p) (hand-free))
    :effect (and (not (at ?i ?p)) (not (hand-free)) (holding ?i)))
  (:action drop
    :parameters (?i - item ?p - place)
    :precondition (and (robot-at ?p) (holding ?i))
    :effect (and (not (holding ?i)) (hand-free) (at ?i ?p))))
