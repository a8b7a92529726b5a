; r2, r3 and r4 burn; r1 is near r2, r5 near r3; r4 is near nothing. The goal needs r1 safe (put
; out r2), r5 not in danger (put out r3) and the alarm raised (one more step, in any room that is
; safe: r1 or r5 once they are): the optimum is 3 steps. r4 may keep burning.
(define (problem fire-1)
  (:domain fire)
  (:objects r1 r2 r3 r4 r5 - room)
  (:init (burning r2) (burning r3) (burning r4) (near r1 r2) (near r5 r3))
  (:goal (and (safe r1) (not (danger r5)) (alarm))))
