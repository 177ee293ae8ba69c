; cogplan warehouse domain: a forklift robot moves crates between racks, docks and stations.
; The forks hold one crate at a time; a crate is scanned where it stands and wrapped at a
; wrapping station. The hall is the floor they all stand in. The words, goals and skills behind
; each name are in domain.toml beside this file.
(define (domain warehouse)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    zone crate - object
    hall rack dock station - zone)

  (:predicates
    (robot-in ?z - zone)
    (forks-free)
    (carrying ?c - crate)
    (stored ?c - crate ?z - zone)
    (scanned ?c - crate)
    (wrapped ?c - crate)
    (wraps ?s - station))

  (:action drive
    :parameters (?from - zone ?to - zone)
    :precondition (and (robot-in ?from) (not (robot-in ?to)))
    :effect (and (robot-in ?to) (not (robot-in ?from))))

  (:action lift
    :parameters (?c - crate ?z - zone)
    :precondition (and (stored ?c ?z) (robot-in ?z) (forks-free))
    :effect (and (carrying ?c) (not (stored ?c ?z)) (not (forks-free))))

  (:action lower
    :parameters (?c - crate ?z - zone)
    :precondition (and (carrying ?c) (robot-in ?z))
    :effect (and (stored ?c ?z) (forks-free) (not (carrying ?c))))

  (:action scan
    :parameters (?c - crate ?z - zone)
    :precondition (and (stored ?c ?z) (robot-in ?z))
    :effect (scanned ?c))

  (:action wrap
    :parameters (?c - crate ?s - station)
    :precondition (and (stored ?c ?s) (wraps ?s) (robot-in ?s) (forks-free))
    :effect (wrapped ?c))
)
