; A room is in danger when it or a room next to it burns; safe is the negation of danger
; (stratum 1 over stratum 0). Raising the alarm needs a safe room.
(define (domain fire)
  (:requirements :typing :negative-preconditions :derived-predicates)
  (:types room)
  (:predicates (burning ?r - room) (near ?r ?s - room) (alarm) (danger ?r - room) (safe ?r - room))
  (:derived (danger ?r - room)
    (or (burning ?r) (exists (?s - room) (and (near ?r ?s) (burning ?s)))))
  (:derived (safe ?r - room) (not (danger ?r)))
  (:action extinguish
    :parameters (?r - room)
    :precondition (burning ?r)
    :effect (not (burning ?r)))
  (:action raise-alarm
    :parameters (?r - room)
    :precondition (and (safe ?r) (not (alarm)))
    :effect (alarm)))
