; Fetch the sponge from the sink and wipe the counter.
(define (problem clean-counter)
  (:domain household)
  (:objects
    kitchen - room
    counter - surface
    sink - container
    sponge - item)
  (:init
    (robot-at kitchen) (hand-empty)
    (in-room counter kitchen) (in-room sink kitchen)
    (open sink) (wipes sponge)
    (in sponge sink))
  (:goal (clean counter)))
