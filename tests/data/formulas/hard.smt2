(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_NIA)
(set-info :source |Autonav test formula, hand-written: a solver-hard query for timeout tests|)
(set-info :status sat)
; autonav: encoding=hand-written steps=1 start=1,1 goal=1000000007,1000000009 max_step=2000000000 inflate=0 margin=0 bounds=0,0,2000000000,2000000000 obstacles=0
; Factoring the semiprime 1000000016000000063 = 1000000007 * 1000000009: z3 does not answer
; within minutes, so a timeout has to stop it.

(declare-const x_0 Int)
(declare-const y_0 Int)
(declare-const x_1 Int)
(declare-const y_1 Int)
(assert (! (and (= x_0 1) (= y_0 1)) :named init))
(assert (! (and (> x_1 1) (> y_1 1) (= (* x_1 y_1) 1000000016000000063)) :named factors))

(check-sat)
(get-value (x_0 y_0 x_1 y_1))
(exit)
