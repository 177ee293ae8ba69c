; Find the blue book in the living room and bring the red book to the operator.
(define (problem bring-book)
  (:domain household)
  (:objects
    kitchen living_room - room
    coffee_table bookshelf - surface
    blue_book red_book - item)
  (:init
    (robot-at kitchen) (hand-empty)
    (on blue_book bookshelf) (on red_book coffee_table))
  (:goal (and (found blue_book) (delivered red_book))))
