(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_LRA)
(set-info :source |Autonav test formula, hand-written: no '; autonav:' header line|)
(set-info :status sat)
; A formula written by hand, without the header that an-encode records: an-solve solves it,
; an-extract refuses it (it cannot know the number of steps).

(declare-const x_0 Real)
(declare-const y_0 Real)
(declare-const x_1 Real)
(declare-const y_1 Real)
(assert (! (and (= x_0 0.0) (= y_0 0.0)) :named init))
(assert (! (and (= x_1 1.5) (= y_1 (- 0.5))) :named goal))

(check-sat)
(get-value (x_0 y_0 x_1 y_1))
(exit)
