; Fetch the sponge from the sink, wipe the counter and put the sponge back.
(define (problem clean-counter)
  (:domain household)
  (:objects
    kitchen - room
    counter - surface
    sink - container
    sponge - item)
  (:init
    (robot-at kitchen) (hand-empty)
    (open sink) (wipes sponge)
    (in sponge sink))
  (:goal (and (clean counter) (in sponge sink))))
