; cogplan household domain: a mobile manipulator with one gripper.
; Rooms are navigation locations; furniture stands in a room; the robot
; must be in that room to act on it. `user` is where the operator stands.
(define (domain household)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    location furniture item - object
    room - location
    surface container - furniture)

  (:constants user - location)

  (:predicates
    (robot-at ?l - location)
    (hand-empty)
    (holding ?o - item)
    (on ?o - item ?s - surface)
    (in ?o - item ?c - container)
    (in-room ?f - furniture ?r - room)
    (openable ?c - container)
    (open ?c - container)
    (clean ?s - surface)
    (wipes ?t - item)
    (found ?o - item))

  ; Drive to another room, or back from the operator.
  (:action navigate
    :parameters (?from - location ?to - room)
    :precondition (and (robot-at ?from) (not (robot-at ?to)))
    :effect (and (robot-at ?to) (not (robot-at ?from))))

  (:action pick
    :parameters (?o - item ?s - surface ?r - room)
    :precondition (and (on ?o ?s) (in-room ?s ?r) (robot-at ?r) (hand-empty))
    :effect (and (holding ?o) (not (on ?o ?s)) (not (hand-empty))))

  (:action place
    :parameters (?o - item ?s - surface ?r - room)
    :precondition (and (holding ?o) (in-room ?s ?r) (robot-at ?r))
    :effect (and (on ?o ?s) (hand-empty) (not (holding ?o))))

  (:action take-out
    :parameters (?o - item ?c - container ?r - room)
    :precondition (and (in ?o ?c) (open ?c) (in-room ?c ?r) (robot-at ?r) (hand-empty))
    :effect (and (holding ?o) (not (in ?o ?c)) (not (hand-empty))))

  (:action put-in
    :parameters (?o - item ?c - container ?r - room)
    :precondition (and (holding ?o) (open ?c) (in-room ?c ?r) (robot-at ?r))
    :effect (and (in ?o ?c) (hand-empty) (not (holding ?o))))

  ; Doors and drawers need the gripper at the handle.
  (:action open
    :parameters (?c - container ?r - room)
    :precondition (and (openable ?c) (not (open ?c)) (in-room ?c ?r) (robot-at ?r) (hand-empty))
    :effect (open ?c))

  (:action close
    :parameters (?c - container ?r - room)
    :precondition (and (openable ?c) (open ?c) (in-room ?c ?r) (robot-at ?r) (hand-empty))
    :effect (not (open ?c)))

  (:action clean
    :parameters (?s - surface ?t - item ?r - room)
    :precondition (and (holding ?t) (wipes ?t) (in-room ?s ?r) (robot-at ?r))
    :effect (clean ?s))

  (:action find
    :parameters (?o - item ?s - surface ?r - room)
    :precondition (and (on ?o ?s) (in-room ?s ?r) (robot-at ?r))
    :effect (found ?o))

  (:action find-inside
    :parameters (?o - item ?c - container ?r - room)
    :precondition (and (in ?o ?c) (open ?c) (in-room ?c ?r) (robot-at ?r))
    :effect (found ?o))

  ; Carry the held object to the operator.
  (:action hand-over
    :parameters (?o - item ?from - room)
    :precondition (and (holding ?o) (robot-at ?from))
    :effect (and (robot-at user) (not (robot-at ?from))))

)
