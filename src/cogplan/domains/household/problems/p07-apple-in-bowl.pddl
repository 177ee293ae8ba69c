; Put the apple into the bowl, carry the bowl to the table and slice a tomato there with the knife.
(define (problem apple-in-bowl)
  (:domain household)
  (:objects
    kitchen - room
    table counter kitchen_floor - surface
    drawer - container
    bowl - vessel
    apple tomato knife - item)
  (:init
    (robot-at kitchen) (hand-empty)
    (openable drawer) (cuts knife) (sliceable tomato)
    (on apple kitchen_floor) (on bowl counter) (on tomato counter) (in knife drawer))
  (:goal (and (in apple bowl) (on bowl table) (sliced tomato))))
