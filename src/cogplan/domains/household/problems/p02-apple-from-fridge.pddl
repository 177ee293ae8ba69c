; Take the apple out of the closed fridge and leave the fridge closed.
(define (problem apple-from-fridge)
  (:domain household)
  (:objects
    kitchen - room
    counter - surface
    fridge - container
    apple - item)
  (:init
    (robot-at kitchen) (hand-empty)
    (openable fridge)
    (in apple fridge))
  (:goal (and (on apple counter) (not (open fridge)))))
