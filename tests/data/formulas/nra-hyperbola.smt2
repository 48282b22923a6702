(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(set-info :source |Autonav test formula, hand-written: an unbounded nonlinear constraint|)
(set-info :status sat)
; autonav: encoding=hand-written steps=2 start=0,0 goal=1,1 max_step=3 inflate=0 margin=0 bounds=-3,-3,3,3 obstacles=0
; The middle way-point lies anywhere on the hyperbola x*y = 1: nothing bounds it, so a model may
; put it at x = 10^400, y = 10^-400, which no double holds.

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
(assert (! (and (= x_2 1.0) (= y_2 1.0)) :named goal))

; ---- Hyperbola ----
(assert (! (= (* x_1 y_1) 1.0) :named hyperbola))

(check-sat)
(get-value (x_0 y_0 x_1 y_1 x_2 y_2))
(exit)
