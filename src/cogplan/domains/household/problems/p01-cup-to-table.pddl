; Move the red cup from the counter to the table.
(define (problem cup-to-table)
  (:domain household)
  (:objects
    kitchen living_room - room
    table counter - surface
    red_cup - vessel)
  (:init
    (robot-at kitchen) (hand-empty)
    (on red_cup counter))
  (:goal (on red_cup table)))
