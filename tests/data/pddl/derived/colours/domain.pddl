; Finishing needs every item red or blue: the precondition's DNF has 2^(number of items)
; disjuncts (16384 for the 14 items of colours-p01), beyond the grounder's 4096.
(define (domain colours)
  (:requirements :typing :disjunctive-preconditions :universal-preconditions)
  (:types item)
  (:predicates (red ?i - item) (blue ?i - item) (done))
  (:action paint-red
    :parameters (?i - item)
    :precondition (not (blue ?i))
    :effect (red ?i))
  (:action paint-blue
    :parameters (?i - item)
    :precondition (not (red ?i))
    :effect (blue ?i))
  (:action finish
    :parameters ()
    :precondition (forall (?i - item) (or (red ?i) (blue ?i)))
    :effect (done)))
