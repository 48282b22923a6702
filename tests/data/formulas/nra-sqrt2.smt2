(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(set-info :source |Autonav test formula, hand-written: way-points at algebraic coordinates|)
(set-info :status sat)
; autonav: encoding=hand-written steps=3 start=0,0 goal=2,1 max_step=3 inflate=0 margin=0 bounds=-3,-3,3,3 obstacles=0
; Way-point 1 sits at x = sqrt(2) and on the smallest root of y^3 - 3y + 1 (about -1.879), way-point 2
; at (-sqrt 2, the middle root of the cubic, about 0.347): z3 prints them as (root-obj ...).

; ---- Way-points ----
(declare-const x_0 Real)
(declare-const y_0 Real)
(declare-const x_1 Real)
(declare-const y_1 Real)
(declare-const x_2 Real)
(declare-const y_2 Real)
(declare-const x_3 Real)
(declare-const y_3 Real)

; ---- Init ----
(assert (! (and (= x_0 0.0) (= y_0 0.0)) :named init))

; ---- Goal ----
(assert (! (and (= x_3 2.0) (= y_3 1.0)) :named goal))

; ---- Algebraic way-points ----
(assert (! (and (= (* x_1 x_1) 2.0) (> x_1 0.0)) :named sqrt2))
(assert (! (and (= (* y_1 y_1 y_1) (- (* 3.0 y_1) 1.0)) (< y_1 0.0)) :named cubic_low))
(assert (! (and (= (* x_2 x_2) 2.0) (< x_2 0.0)) :named minus_sqrt2))
(assert (! (and (= (* y_2 y_2 y_2) (- (* 3.0 y_2) 1.0)) (> y_2 0.0) (< y_2 1.0)) :named cubic_mid))

(check-sat)
(get-value (x_0 y_0 x_1 y_1 x_2 y_2 x_3 y_3))
(exit)
