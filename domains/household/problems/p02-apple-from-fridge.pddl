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
    (in-room counter kitchen) (in-room fridge kitchen)
    (openable fridge)
    (in apple fridge))
  (:goal (and (holding apple) (not (open fridge)))))
