; 11 of the 14 items have a colour; i12, i13 and i14 need one paint step each, then finish:
; the optimum is 4 steps.
(define (problem colours-1)
  (:domain colours)
  (:objects i1 i2 i3 i4 i5 i6 i7 i8 i9 i10 i11 i12 i13 i14 - item)
  (:init (red i1) (red i2) (red i3) (red i4) (red i5) (red i6) (blue i7) (blue i8) (blue i9) (blue i10) (blue i11))
  (:goal (done)))
