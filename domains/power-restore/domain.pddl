; A small power network in the shape of the IPC 2004 power supply restoration domain (psr):
; recursive derived predicates, equality on constants, a universal precondition and goal over
; a negated derived predicate, and a conditional effect whose condition is derived.
(define (domain restore)
  (:requirements :adl :derived-predicates)
  (:types device side line)
  (:constants side1 side2 - side earth - device)
  (:predicates (closed ?d - device) (breaker ?d - device) (faulty ?l - line)
               (ext ?l - line ?d - device ?s - side)
               (con ?d - device ?sd - side ?e - device ?se - side)
               (unsafe ?d - device ?s - side) (affected ?d - device)
               (upstream ?d - device ?sd - side ?e - device ?se - side) (fed ?l - line))
  ; power flows out of ?d's side ?sd ... up to ?e's side ?se
  (:derived (upstream ?d - device ?sd - side ?e - device ?se - side)
    (and (closed ?d)
         (or (and (= ?sd side1) (con ?d side2 ?e ?se))
             (exists (?z - device)
               (and (closed ?z) (con ?z side2 ?e ?se) (upstream ?d ?sd ?z side1))))))
  ; closing ?d on side ?s would connect a faulty line
  (:derived (unsafe ?d - device ?s - side)
    (and (closed ?d)
         (= ?s side1)
         (or (exists (?l - line) (and (ext ?l ?d side2) (faulty ?l)))
             (exists (?e - device) (and (con ?d side2 ?e side1) (unsafe ?e side1))))))
  (:derived (affected ?d - device)
    (and (breaker ?d) (exists (?s - side) (unsafe ?d ?s))))
  (:derived (fed ?l - line)
    (exists (?d - device)
      (and (closed ?d) (ext ?l ?d side2)
           (or (breaker ?d)
               (exists (?b - device) (and (breaker ?b) (upstream ?b side1 ?d side1)))))))
  (:action open
    :parameters (?d - device)
    :precondition (and (not (= ?d earth)) (closed ?d) (forall (?b - device) (not (affected ?b))))
    :effect (not (closed ?d)))
  (:action close
    :parameters (?d - device)
    :precondition (and (not (= ?d earth)) (not (closed ?d))
                       (forall (?b - device) (not (affected ?b))))
    :effect (closed ?d))
  ; the protection trips every affected breaker
  (:action wait
    :parameters ()
    :precondition (exists (?b - device) (affected ?b))
    :effect (forall (?b - device) (when (affected ?b) (not (closed ?b))))))
