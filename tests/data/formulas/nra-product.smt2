(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(set-info :source |Autonav test formula, hand-written: a nonlinear constraint with rational models|)
(set-info :status sat)
; autonav: encoding=hand-written steps=2 start=0,0 goal=3,3 max_step=3 inflate=0 margin=0 bounds=0,0,4,4 obstacles=0
; The middle way-point lies on the hyperbola x*y = 3 with x = 2, so y = 3/2; both z3 and cvc5 solve it.

; ---- Way-points ----
(declare-const x_0 Real)
(declare-const y_0 Real)
(declare-const x_1 Real)
(declare-const y_1 Real)
(declare-const x_2 Real)
(declare-const y_2 Real)

; ---- Init ----
(assert (! (and (= x_0 0.0) (= y_0 0.0)) :named init))

; ---- Goal ----
(assert (! (and (= x_2 3.0) (= y_2 3.0)) :named goal))

; ---- Hyperbola ----
(assert (! (= (* x_1 y_1) 3.0) :named hyperbola))
(assert (! (= x_1 2.0) :named column))

(check-sat)
(get-value (x_0 y_0 x_1 y_1 x_2 y_2))
(exit)
