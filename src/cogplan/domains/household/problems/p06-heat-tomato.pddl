; Heat the tomato in the closed microwave and serve it on the table, the microwave shut again.
(define (problem heat-tomato)
  (:domain household)
  (:objects
    kitchen - room
    table counter - surface
    microwave - container
    tomato - item)
  (:init
    (robot-at kitchen) (hand-empty)
    (openable microwave) (heats microwave) (switchable microwave)
    (on tomato counter))
  (:goal (and (hot tomato) (on tomato table) (not (open microwave)))))
