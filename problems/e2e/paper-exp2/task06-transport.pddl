; Experiment 2, task 6 (transport): a crate is ready at cart-6; a mobile robot takes it to bay-6.
(define (problem exp2-task06-transport)
  (:domain service)
  (:objects
    mobile_1 - mobile
    crate6 - item
    cart-6 bay-6 - location)
  (:init (ready crate6 cart-6))
  (:goal (delivered crate6 bay-6)))
