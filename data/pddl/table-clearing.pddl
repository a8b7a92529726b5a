; The table-clearing domain of "Planning clearing actions in cluttered scenes by phasing in
; geometrical constraints", as tabula plans with it. Relational facts (on, block_grasp,
; block_push) come from the scene's geometry; ik_unfeasible_* from reachability checks (added
; lazily, Algorithm 1); ungraspable and push_unavailable from geometry (too wide for the gripper;
; no push length along that direction). A push moves the object: it is then assumed isolated and
; graspable, and its reachability facts no longer hold (a grasp deletes none of them).
(define (domain table-clearing)
 (:requirements :typing :negative-preconditions :universal-preconditions :action-costs)
 (:types obj dir)
 (:predicates (removed ?o - obj) (on ?a ?b - obj) (block_grasp ?a ?b - obj)
   (block_push ?a ?b - obj ?d - dir) (ik_unfeasible_grasp ?o - obj)
   (ik_unfeasible_push ?o - obj ?d - dir) (ungraspable ?o - obj) (push_unavailable ?o - obj ?d - dir))
 (:functions (total-cost) - number (push-cost ?o - obj ?d - dir) - number)
 (:action grasp :parameters (?o - obj)
  :precondition (and (not (removed ?o)) (not (ik_unfeasible_grasp ?o)) (not (ungraspable ?o))
    (forall (?x - obj) (and (not (on ?x ?o)) (not (block_grasp ?x ?o)))))
  :effect (and (removed ?o) (forall (?x - obj) (and (not (on ?o ?x)) (not (block_grasp ?o ?x))))
    (forall (?x - obj ?e - dir) (not (block_push ?o ?x ?e))) (increase (total-cost) 1)))
 (:action push :parameters (?o - obj ?d - dir)
  :precondition (and (not (removed ?o)) (not (ik_unfeasible_push ?o ?d)) (not (push_unavailable ?o ?d))
    (forall (?x - obj) (and (not (block_push ?x ?o ?d)) (not (on ?x ?o)) (not (on ?o ?x)))))
  :effect (and (forall (?x - obj) (and (not (block_grasp ?o ?x)) (not (block_grasp ?x ?o))))
    (forall (?x - obj ?e - dir) (and (not (block_push ?o ?x ?e)) (not (block_push ?x ?o ?e))))
    (not (ik_unfeasible_grasp ?o)) (forall (?e - dir) (not (ik_unfeasible_push ?o ?e)))
    (increase (total-cost) (push-cost ?o ?d)))))
