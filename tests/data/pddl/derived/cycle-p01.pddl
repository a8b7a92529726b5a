(define (problem cycle-1)
  (:domain cycle)
  (:init)
  (:goal (p)))
