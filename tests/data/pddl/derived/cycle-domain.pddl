; Not stratified: p holds when q does not, q when p does (p depends on its own negation).
(define (domain cycle)
  (:requirements :negative-preconditions :derived-predicates)
  (:predicates (p) (q) (r))
  (:derived (p) (not (q)))
  (:derived (q) (and (p) (r)))
  (:action set-r :parameters () :precondition (not (r)) :effect (r)))
