; Experiment 2, task 10 (transport): a crate is ready at cart-10; a mobile robot takes it to
; bay-10.
(define (problem exp2-task10-transport)
  (:domain service)
  (:objects
    mobile_1 - mobile
    crate10 - item
    cart-10 bay-10 - location)
  (:init (ready crate10 cart-10))
  (:goal (delivered crate10 bay-10)))
