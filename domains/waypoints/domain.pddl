; A ROSPlan-style waypoint domain (after ROSPlan's turtlebot demo domain), classical instead of
; temporal: robots undock, localise, go from waypoint to waypoint, dock, and inspect or pick up
; objects at waypoints. Waypoint objects are the scenario's road-map waypoints.
;
; Robots are abstract types (docs/domains.md): a problem names placeholder robots (mobile_1,
; manipulator_1); a humanoid is both (`either`). Every action names the waypoint where it
; happens; goto_waypoint happens at ?to (the scenario maps it so).
(define (domain waypoints)
  (:requirements :strips :typing)
  (:types
    robot waypoint item - object
    mobile manipulator humanoid - robot)

  (:predicates
    (robot_at ?v - robot ?wp - waypoint)
    (visited ?wp - waypoint)
    (inspected ?wp - waypoint)
    (undocked ?v - robot)
    (docked ?v - robot)
    (localised ?v - robot)
    (dock_at ?wp - waypoint)
    (object_at ?o - item ?wp - waypoint)
    (picked ?o - item))

  (:action goto_waypoint
    :parameters (?v - (either mobile humanoid) ?from ?to - waypoint)
    :precondition (and (robot_at ?v ?from) (localised ?v) (undocked ?v))
    :effect (and (not (robot_at ?v ?from)) (robot_at ?v ?to) (visited ?to)))

  (:action localise
    :parameters (?v - (either mobile humanoid) ?wp - waypoint)
    :precondition (and (robot_at ?v ?wp) (undocked ?v))
    :effect (localised ?v))

  (:action dock
    :parameters (?v - (either mobile humanoid) ?wp - waypoint)
    :precondition (and (dock_at ?wp) (robot_at ?v ?wp) (undocked ?v))
    :effect (and (docked ?v) (not (undocked ?v))))

  (:action undock
    :parameters (?v - (either mobile humanoid) ?wp - waypoint)
    :precondition (and (dock_at ?wp) (robot_at ?v ?wp) (docked ?v))
    :effect (and (not (docked ?v)) (undocked ?v)))

  (:action inspect_waypoint
    :parameters (?v - (either mobile humanoid) ?wp - waypoint)
    :precondition (and (robot_at ?v ?wp) (localised ?v))
    :effect (inspected ?wp))

  ; A fixed arm (or a humanoid) picks an object at its waypoint.
  (:action pick_object
    :parameters (?a - (either manipulator humanoid) ?o - item ?wp - waypoint)
    :precondition (object_at ?o ?wp)
    :effect (and (not (object_at ?o ?wp)) (picked ?o))))
