; A node is reachable from home along the links built so far (recursive derived predicate).
(define (domain reach)
  (:requirements :typing :equality :derived-predicates :action-costs)
  (:types node)
  (:constants home - node)
  (:predicates (possible ?a ?b - node) (link ?a ?b - node) (reachable ?x - node))
  (:functions (total-cost) - number (build-cost ?a ?b - node) - number)
  (:derived (reachable ?x - node)
    (or (= ?x home)
        (exists (?y - node) (and (link ?y ?x) (reachable ?y)))))
  (:action build
    :parameters (?a ?b - node)
    :precondition (and (possible ?a ?b) (not (link ?a ?b)))
    :effect (and (link ?a ?b) (increase (total-cost) (build-cost ?a ?b)))))
