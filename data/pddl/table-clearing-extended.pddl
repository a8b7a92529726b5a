; The extended table-clearing domain of tabula (`--actions extended` with several grasp poses):
; the paper's domain (table-clearing.pddl) with a grasp candidate per grasp. Each object has up to
; M grasp candidates g1..gM (gpose objects; g1 is the paper's grasp: from above, across the
; narrow side, at the footprint centroid); block_grasp, ik_unfeasible_grasp and the grasp action
; are per candidate, and grasp_unavailable marks the candidates an object does not have (too
; wide across the fingers, or fewer candidates than M). An object is grasp-blocked only when every
; candidate is. A push moves the object: it is then assumed isolated and graspable by every
; candidate, and its reachability facts no longer hold (a grasp deletes none of them). With
; --graspable-pulls on (the default), the push of an object along its direction nearest to the
; robot may be a pull until graspable (the closed gripper on its top drags it; the same action,
; its block_push facts and push-cost those of the pull's own sweeps).
; push_aside (pushes that make room, predicates/room_push.hpp) pushes ?o along ?d by the least
; length at which it no longer blocks candidate ?g of ?n; it is offered (the static
; aside_offered) only where that push meets nothing and ?o blocks no new grasp there, so it
; deletes just that block_grasp fact and, like a push, ?o's grasp and push reachability facts
; (ik_unfeasible_aside facts stay: nothing adds them, and the loop replans after every step).
(define (domain table-clearing-extended)
 (:requirements :typing :negative-preconditions :universal-preconditions :action-costs)
 (:types obj dir gpose)
 (:predicates (removed ?o - obj) (on ?a ?b - obj) (block_grasp ?a ?b - obj ?g - gpose)
   (block_push ?a ?b - obj ?d - dir) (ik_unfeasible_grasp ?o - obj ?g - gpose)
   (ik_unfeasible_push ?o - obj ?d - dir) (grasp_unavailable ?o - obj ?g - gpose)
   (push_unavailable ?o - obj ?d - dir)
   (aside_offered ?o - obj ?d - dir ?n - obj ?g - gpose)
   (ik_unfeasible_aside ?o - obj ?d - dir ?n - obj ?g - gpose))
 (:functions (total-cost) - number (push-cost ?o - obj ?d - dir) - number
   (aside-cost ?o - obj ?d - dir ?n - obj ?g - gpose) - number)
 (:action grasp :parameters (?o - obj ?g - gpose)
  :precondition (and (not (removed ?o)) (not (ik_unfeasible_grasp ?o ?g))
    (not (grasp_unavailable ?o ?g))
    (forall (?x - obj) (and (not (on ?x ?o)) (not (block_grasp ?x ?o ?g)))))
  :effect (and (removed ?o) (forall (?x - obj) (not (on ?o ?x)))
    (forall (?x - obj ?h - gpose) (not (block_grasp ?o ?x ?h)))
    (forall (?x - obj ?e - dir) (not (block_push ?o ?x ?e))) (increase (total-cost) 1)))
 (:action push :parameters (?o - obj ?d - dir)
  :precondition (and (not (removed ?o)) (not (ik_unfeasible_push ?o ?d)) (not (push_unavailable ?o ?d))
    (forall (?x - obj) (and (not (block_push ?x ?o ?d)) (not (on ?x ?o)) (not (on ?o ?x)))))
  :effect (and (forall (?x - obj ?h - gpose) (and (not (block_grasp ?o ?x ?h)) (not (block_grasp ?x ?o ?h))))
    (forall (?x - obj ?e - dir) (and (not (block_push ?o ?x ?e)) (not (block_push ?x ?o ?e))))
    (forall (?h - gpose) (not (ik_unfeasible_grasp ?o ?h))) (forall (?e - dir) (not (ik_unfeasible_push ?o ?e)))
    (increase (total-cost) (push-cost ?o ?d))))
 (:action push_aside :parameters (?o - obj ?d - dir ?n - obj ?g - gpose)
  :precondition (and (aside_offered ?o ?d ?n ?g) (not (removed ?o))
    (not (ik_unfeasible_aside ?o ?d ?n ?g)) (forall (?x - obj) (and (not (on ?x ?o)) (not (on ?o ?x)))))
  :effect (and (not (block_grasp ?o ?n ?g))
    (forall (?h - gpose) (not (ik_unfeasible_grasp ?o ?h))) (forall (?e - dir) (not (ik_unfeasible_push ?o ?e)))
    (increase (total-cost) (aside-cost ?o ?d ?n ?g))))
)
