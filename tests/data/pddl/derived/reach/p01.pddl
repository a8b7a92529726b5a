; Links (cost): home-a 2, a-b 2, b-d 2, home-c 5, c-d 2, a-d 7, d-e 1.
; Reaching d: home-a-b-d = 6, home-c-d = 7, home-a-d = 9: the optimum is 6 (three builds).
(define (problem reach-1)
  (:domain reach)
  (:objects a b c d e - node)
  (:init (possible home a) (possible a b) (possible b d) (possible home c) (possible c d)
         (possible a d) (possible d e)
         (= (build-cost home a) 2) (= (build-cost a b) 2) (= (build-cost b d) 2)
         (= (build-cost home c) 5) (= (build-cost c d) 2) (= (build-cost a d) 7)
         (= (build-cost d e) 1) (= (total-cost) 0))
  (:goal (reachable d))
  (:metric minimize (total-cost)))
