; Move the red cup from the counter to the table.
(define (problem cup-to-table)
  (:domain household)
  (:objects
    kitchen living_room - room
    table counter - surface
    red_cup - item)
  (:init
    (robot-at kitchen) (hand-empty)
    (in-room table kitchen) (in-room counter kitchen)
    (on red_cup counter))
  (:goal (on red_cup table)))
