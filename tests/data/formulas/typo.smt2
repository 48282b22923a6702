(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_LRA)
(set-info :source |Autonav test formula, hand-written: an undeclared symbol|)
(set-info :status unknown)
; autonav: encoding=hand-written steps=1 start=0,0 goal=1,1 max_step=2 inflate=0 margin=0 bounds=0,0,2,2 obstacles=0
; y_9 is not declared: z3 prints an error for that assertion and still answers sat, cvc5 stops.

(declare-const x_0 Real)
(declare-const y_0 Real)
(declare-const x_1 Real)
(declare-const y_1 Real)
(assert (! (and (= x_0 0.0) (= y_0 0.0)) :named init))
(assert (! (and (= x_1 1.0) (= y_1 y_9)) :named goal))

(check-sat)
(get-value (x_0 y_0 x_1 y_1))
(exit)
