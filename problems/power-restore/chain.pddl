; breaker cb feeds switch s1, which feeds switch s2; s1 also supplies line good, s2 supplies
; line bad, which is faulty. Closed as they are, cb is affected: the protection must trip it
; (wait), s2 be opened, cb closed again so that good is fed.
(define (problem restore-chain)
  (:domain restore)
  (:objects cb s1 s2 - device good bad - line)
  (:init (breaker cb) (closed cb) (closed s1) (closed s2) (faulty bad)
         (con cb side2 s1 side1) (con s1 side2 s2 side1)
         (ext good s1 side2) (ext bad s2 side2))
  (:goal (and (forall (?b - device) (not (affected ?b))) (fed good))))
