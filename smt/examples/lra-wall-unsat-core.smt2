(set-option :produce-models true)
(set-option :produce-unsat-cores true)
(set-info :smt-lib-version 2.6)
(set-logic QF_LRA)
(set-info :source |Autonav hand-written example: a wall across the map, unsat, with its core|)
(set-info :status unsat)
; autonav: encoding=lra-faces steps=2 start=1,1 goal=9,1 max_step=5 inflate=0.2 margin=0.001 bounds=0,0,10,10 obstacles=1
; The wall x in [4, 6], y in [0, 10] spans the whole map, so no path exists. The named
; assertions let the solver say why: (get-unsat-core) lists a subset such as init, goal, free_0_0,
; free_1_0 with bounds_* (z3 4.8.12) or mov_* (cvc5 1.0.3). an-encode writes the same names but
; asks for get-value, not a core; add the two core lines to any of its formulas to ask "why?".

; ---- Way-points ----
(declare-const x_0 Real)
(declare-const y_0 Real)
(declare-const x_1 Real)
(declare-const y_1 Real)
(declare-const x_2 Real)
(declare-const y_2 Real)

; ---- Init ----
(assert (! (and (= x_0 1.0) (= y_0 1.0)) :named init))

; ---- Goal ----
(assert (! (or (and (= x_0 9.0) (= y_0 1.0)) (and (= x_1 9.0) (= y_1 1.0))
               (and (= x_2 9.0) (= y_2 1.0))) :named goal))
(assert (! (=> (and (= x_0 9.0) (= y_0 1.0)) (and (= x_1 9.0) (= y_1 1.0))) :named stay_0))
(assert (! (=> (and (= x_1 9.0) (= y_1 1.0)) (and (= x_2 9.0) (= y_2 1.0))) :named stay_1))

; ---- Mov ----
(assert (! (and (< (- x_1 x_0) 5.0) (< (- x_0 x_1) 5.0) (< (- y_1 y_0) 5.0) (< (- y_0 y_1) 5.0)) :named mov_0))
(assert (! (and (< (- x_2 x_1) 5.0) (< (- x_1 x_2) 5.0) (< (- y_2 y_1) 5.0) (< (- y_1 y_2) 5.0)) :named mov_1))

; ---- Bounds ----
(assert (! (and (>= x_0 0.201) (<= x_0 9.799) (>= y_0 0.201) (<= y_0 9.799)) :named bounds_0))
(assert (! (and (>= x_1 0.201) (<= x_1 9.799) (>= y_1 0.201) (<= y_1 9.799)) :named bounds_1))
(assert (! (and (>= x_2 0.201) (<= x_2 9.799) (>= y_2 0.201) (<= y_2 9.799)) :named bounds_2))

; ---- Obstacles ----
; The wall inflated by 0.201 m: x in [3.799, 6.201], y in [-0.201, 10.201].
(assert (! (or (and (<= x_0 3.799) (<= x_1 3.799)) (and (>= x_0 6.201) (>= x_1 6.201))
               (and (<= y_0 (- 0.201)) (<= y_1 (- 0.201))) (and (>= y_0 10.201) (>= y_1 10.201))) :named free_0_0))
(assert (! (or (and (<= x_1 3.799) (<= x_2 3.799)) (and (>= x_1 6.201) (>= x_2 6.201))
               (and (<= y_1 (- 0.201)) (<= y_2 (- 0.201))) (and (>= y_1 10.201) (>= y_2 10.201))) :named free_1_0))

(check-sat)
(get-unsat-core)
(exit)
