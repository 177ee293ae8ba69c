; Move the spoon from the closed drawer into the sink, then close the drawer again.
(define (problem tidy-spoon)
  (:domain household)
  (:objects
    kitchen - room
    drawer sink - container
    spoon - item)
  (:init
    (robot-at kitchen) (hand-empty)
    (openable drawer) (open sink)
    (in spoon drawer))
  (:goal (and (in spoon sink) (not (open drawer)))))
