; cogplan household domain: a mobile manipulator with one gripper in a home.
;
; Places are rooms, pieces of furniture and the operator's spot `user`: the robot drives
; between them and acts on the furniture it stands at. Items lie on surfaces (each room's
; floor is one) or in containers, and vessels (bowls, cups, plates) are items that hold
; other items and carry them along. Appliances heat, cool, rinse and light; the words,
; goals, skills and perception behind each name are in domain.toml beside this file.
(define (domain household)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    location item - object
    room furniture - location
    surface container appliance - furniture
    vessel - item)

  (:constants user - location)

  (:predicates
    (robot-at ?l - location)
    (hand-empty)
    (holding ?o - item)
    (on ?o - item ?s - object)
    (in ?o - item ?c - object)
    (openable ?c - container)
    (open ?c - container)
    (clean ?x - object)
    (wipes ?t - item)
    (cuts ?t - item)
    (sliceable ?o - item)
    (sliced ?o - item)
    (heats ?c - container)
    (cools ?c - container)
    (hot ?o - item)
    (cold ?o - item)
    (faucet-at ?f - appliance ?c - container)
    (switchable ?a - furniture)
    (switched-on ?a - furniture)
    (found ?o - item)
    (delivered ?o - item))

  ; Drive from one place to another: a room, a piece of furniture, the operator.
  (:action navigate
    :parameters (?from - location ?to - location)
    :precondition (and (robot-at ?from) (not (robot-at ?to)))
    :effect (and (robot-at ?to) (not (robot-at ?from))))

  (:action pick
    :parameters (?o - item ?s - surface)
    :precondition (and (on ?o ?s) (robot-at ?s) (hand-empty))
    :effect (and (holding ?o) (not (on ?o ?s)) (not (hand-empty))))

  (:action place
    :parameters (?o - item ?s - surface)
    :precondition (and (holding ?o) (robot-at ?s))
    :effect (and (on ?o ?s) (hand-empty) (not (holding ?o))))

  (:action take-out
    :parameters (?o - item ?c - container)
    :precondition (and (in ?o ?c) (open ?c) (robot-at ?c) (hand-empty))
    :effect (and (holding ?o) (not (in ?o ?c)) (not (hand-empty))))

  (:action put-in
    :parameters (?o - item ?c - container)
    :precondition (and (holding ?o) (open ?c) (robot-at ?c))
    :effect (and (in ?o ?c) (hand-empty) (not (holding ?o))))

  ; Vessels are reached where they stand: on a surface, or in an open container.
  (:action put-in-vessel
    :parameters (?o - item ?v - vessel ?s - surface)
    :precondition (and (holding ?o) (on ?v ?s) (robot-at ?s))
    :effect (and (in ?o ?v) (hand-empty) (not (holding ?o))))

  (:action take-from-vessel
    :parameters (?o - item ?v - vessel ?s - surface)
    :precondition (and (in ?o ?v) (on ?v ?s) (robot-at ?s) (hand-empty))
    :effect (and (holding ?o) (not (in ?o ?v)) (not (hand-empty))))

  ; Doors and drawers need the gripper at the handle.
  (:action open
    :parameters (?c - container)
    :precondition (and (openable ?c) (not (open ?c)) (robot-at ?c) (hand-empty))
    :effect (open ?c))

  (:action close
    :parameters (?c - container)
    :precondition (and (openable ?c) (open ?c) (robot-at ?c) (hand-empty))
    :effect (not (open ?c)))

  ; Wipe a surface with a held wiping tool.
  (:action clean
    :parameters (?s - surface ?t - item)
    :precondition (and (holding ?t) (wipes ?t) (robot-at ?s))
    :effect (clean ?s))

  ; Rinse an item lying in a sink under its faucet: the skill runs the water and turns it off.
  (:action rinse
    :parameters (?o - item ?c - container ?f - appliance)
    :precondition (and (in ?o ?c) (faucet-at ?f ?c) (robot-at ?c) (hand-empty))
    :effect (clean ?o))

  ; The closed microwave, switched on with the item inside, heats it alone and stops by itself when
  ; it is hot (its timer): the robot is free meanwhile, and no robot fact is read.
  (:action heat
    :parameters (?o - item ?c - container)
    :precondition (and (in ?o ?c) (heats ?c) (not (open ?c)) (switched-on ?c))
    :effect (and (hot ?o) (not (cold ?o)) (not (switched-on ?c))))

  ; The closed fridge chills the item inside alone, the robot free meanwhile.
  (:action cool
    :parameters (?o - item ?c - container)
    :precondition (and (in ?o ?c) (cools ?c) (not (open ?c)))
    :effect (and (cold ?o) (not (hot ?o))))

  ; Cut an item lying on a surface with a held knife.
  (:action slice
    :parameters (?o - item ?s - surface ?k - item)
    :precondition (and (on ?o ?s) (sliceable ?o) (holding ?k) (cuts ?k) (robot-at ?s))
    :effect (sliced ?o))

  ; Press an appliance's switch; a held item does not stop the robot pressing it.
  (:action switch-on
    :parameters (?a - furniture)
    :precondition (and (switchable ?a) (not (switched-on ?a)) (robot-at ?a))
    :effect (switched-on ?a))

  (:action switch-off
    :parameters (?a - furniture)
    :precondition (and (switchable ?a) (switched-on ?a) (robot-at ?a))
    :effect (not (switched-on ?a)))

  (:action find
    :parameters (?o - item ?s - surface)
    :precondition (and (on ?o ?s) (robot-at ?s))
    :effect (found ?o))

  (:action find-inside
    :parameters (?o - item ?c - container)
    :precondition (and (in ?o ?c) (open ?c) (robot-at ?c))
    :effect (found ?o))

  ; Give the held item to the operator, who takes it: the gripper is free again.
  (:action hand-over
    :parameters (?o - item)
    :precondition (and (holding ?o) (robot-at user))
    :effect (and (delivered ?o) (hand-empty) (not (holding ?o))))

)
