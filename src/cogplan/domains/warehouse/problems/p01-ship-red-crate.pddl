; Wrap the red crate and leave it at dock 1, scanned.
(define (problem ship-red-crate)
  (:domain warehouse)
  (:objects
    rack_a - rack
    dock_1 - dock
    wrapper - station
    red_crate - crate)
  (:init (robot-in rack_a) (forks-free) (wraps wrapper) (stored red_crate rack_a))
  (:goal (and (wrapped red_crate) (scanned red_crate) (stored red_crate dock_1))))
