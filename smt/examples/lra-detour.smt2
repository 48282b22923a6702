(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_LRA)
(set-info :source |Autonav hand-written example: lra-faces, one block, a detour over it|)
(set-info :status sat)
; autonav: encoding=lra-faces steps=4 start=1,1 goal=9,1 max_step=3.5 inflate=0.2 margin=0.001 bounds=0,0,10,10 obstacles=1
; A disc of radius 0.2 m (+ 0.001 m margin) goes from (1, 1) to (9, 1) in 4 moves of less than
; 3.5 m per axis. The block x in [4, 6], y in [0, 4] sits between them, so the path climbs over
; it: e.g. (1, 1) (3, 4.3) (6.3, 4.3) (9, 1) (9, 1). Written by hand in an-encode's layout.

; ---- Way-points ----
(declare-const x_0 Real)
(declare-const y_0 Real)
(declare-const x_1 Real)
(declare-const y_1 Real)
(declare-const x_2 Real)
(declare-const y_2 Real)
(declare-const x_3 Real)
(declare-const y_3 Real)
(declare-const x_4 Real)
(declare-const y_4 Real)

; ---- Init ----
(assert (! (and (= x_0 1.0) (= y_0 1.0)) :named init))

; ---- Goal ----
; Reached at some way-point, then kept.
(assert (! (or (and (= x_0 9.0) (= y_0 1.0)) (and (= x_1 9.0) (= y_1 1.0))
               (and (= x_2 9.0) (= y_2 1.0)) (and (= x_3 9.0) (= y_3 1.0))
               (and (= x_4 9.0) (= y_4 1.0))) :named goal))
(assert (! (=> (and (= x_0 9.0) (= y_0 1.0)) (and (= x_1 9.0) (= y_1 1.0))) :named stay_0))
(assert (! (=> (and (= x_1 9.0) (= y_1 1.0)) (and (= x_2 9.0) (= y_2 1.0))) :named stay_1))
(assert (! (=> (and (= x_2 9.0) (= y_2 1.0)) (and (= x_3 9.0) (= y_3 1.0))) :named stay_2))
(assert (! (=> (and (= x_3 9.0) (= y_3 1.0)) (and (= x_4 9.0) (= y_4 1.0))) :named stay_3))

; ---- Mov ----
; |x_{t+1} - x_t| < 3.5 and |y_{t+1} - y_t| < 3.5, two linear atoms each.
(assert (! (and (< (- x_1 x_0) 3.5) (< (- x_0 x_1) 3.5) (< (- y_1 y_0) 3.5) (< (- y_0 y_1) 3.5)) :named mov_0))
(assert (! (and (< (- x_2 x_1) 3.5) (< (- x_1 x_2) 3.5) (< (- y_2 y_1) 3.5) (< (- y_1 y_2) 3.5)) :named mov_1))
(assert (! (and (< (- x_3 x_2) 3.5) (< (- x_2 x_3) 3.5) (< (- y_3 y_2) 3.5) (< (- y_2 y_3) 3.5)) :named mov_2))
(assert (! (and (< (- x_4 x_3) 3.5) (< (- x_3 x_4) 3.5) (< (- y_4 y_3) 3.5) (< (- y_3 y_4) 3.5)) :named mov_3))

; ---- Bounds ----
; The map 0,0,10,10 shrunk by 0.201 m.
(assert (! (and (>= x_0 0.201) (<= x_0 9.799) (>= y_0 0.201) (<= y_0 9.799)) :named bounds_0))
(assert (! (and (>= x_1 0.201) (<= x_1 9.799) (>= y_1 0.201) (<= y_1 9.799)) :named bounds_1))
(assert (! (and (>= x_2 0.201) (<= x_2 9.799) (>= y_2 0.201) (<= y_2 9.799)) :named bounds_2))
(assert (! (and (>= x_3 0.201) (<= x_3 9.799) (>= y_3 0.201) (<= y_3 9.799)) :named bounds_3))
(assert (! (and (>= x_4 0.201) (<= x_4 9.799) (>= y_4 0.201) (<= y_4 9.799)) :named bounds_4))

; ---- Obstacles ----
; obstacle 0 inflated by 0.201 m: x in [3.799, 6.201], y in [-0.201, 4.201]. Each segment has
; both end points left of it, right of it, below or above it.
(assert (! (or (and (<= x_0 3.799) (<= x_1 3.799)) (and (>= x_0 6.201) (>= x_1 6.201))
               (and (<= y_0 (- 0.201)) (<= y_1 (- 0.201))) (and (>= y_0 4.201) (>= y_1 4.201))) :named free_0_0))
(assert (! (or (and (<= x_1 3.799) (<= x_2 3.799)) (and (>= x_1 6.201) (>= x_2 6.201))
               (and (<= y_1 (- 0.201)) (<= y_2 (- 0.201))) (and (>= y_1 4.201) (>= y_2 4.201))) :named free_1_0))
(assert (! (or (and (<= x_2 3.799) (<= x_3 3.799)) (and (>= x_2 6.201) (>= x_3 6.201))
               (and (<= y_2 (- 0.201)) (<= y_3 (- 0.201))) (and (>= y_2 4.201) (>= y_3 4.201))) :named free_2_0))
(assert (! (or (and (<= x_3 3.799) (<= x_4 3.799)) (and (>= x_3 6.201) (>= x_4 6.201))
               (and (<= y_3 (- 0.201)) (<= y_4 (- 0.201))) (and (>= y_3 4.201) (>= y_4 4.201))) :named free_3_0))

(check-sat)
(get-value (x_0 y_0 x_1 y_1 x_2 y_2 x_3 y_3 x_4 y_4))
(exit)
