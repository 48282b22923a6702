(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(set-info :source |Autonav hand-written example: nra-paper, one block, a detour over it|)
(set-info :status sat)
; autonav: encoding=nra-paper steps=4 start=1,1 goal=9,1 max_step=3.5 inflate=0.2 margin=0.001 bounds=0,0,10,10 obstacles=1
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

; ---- Obs_freepath ----
; For each segment t, a line a_t*x + b_t*y + c_t = 0 with both end points strictly on its positive
; side and the four corners of the inflated block (x in [3.799, 6.201], y in [-0.201, 4.201])
; strictly on its negative side. Products of two unknowns make this QF_NRA.
(declare-const a_0_0 Real)
(declare-const b_0_0 Real)
(declare-const c_0_0 Real)
(declare-const a_1_0 Real)
(declare-const b_1_0 Real)
(declare-const c_1_0 Real)
(declare-const a_2_0 Real)
(declare-const b_2_0 Real)
(declare-const c_2_0 Real)
(declare-const a_3_0 Real)
(declare-const b_3_0 Real)
(declare-const c_3_0 Real)
(assert (! (and (> (+ (* a_0_0 x_0) (* b_0_0 y_0) c_0_0) 0.0) (> (+ (* a_0_0 x_1) (* b_0_0 y_1) c_0_0) 0.0)
                (< (+ (* a_0_0 3.799) (* b_0_0 (- 0.201)) c_0_0) 0.0) (< (+ (* a_0_0 3.799) (* b_0_0 4.201) c_0_0) 0.0)
                (< (+ (* a_0_0 6.201) (* b_0_0 (- 0.201)) c_0_0) 0.0) (< (+ (* a_0_0 6.201) (* b_0_0 4.201) c_0_0) 0.0)) :named free_0_0))
(assert (! (and (> (+ (* a_1_0 x_1) (* b_1_0 y_1) c_1_0) 0.0) (> (+ (* a_1_0 x_2) (* b_1_0 y_2) c_1_0) 0.0)
                (< (+ (* a_1_0 3.799) (* b_1_0 (- 0.201)) c_1_0) 0.0) (< (+ (* a_1_0 3.799) (* b_1_0 4.201) c_1_0) 0.0)
                (< (+ (* a_1_0 6.201) (* b_1_0 (- 0.201)) c_1_0) 0.0) (< (+ (* a_1_0 6.201) (* b_1_0 4.201) c_1_0) 0.0)) :named free_1_0))
(assert (! (and (> (+ (* a_2_0 x_2) (* b_2_0 y_2) c_2_0) 0.0) (> (+ (* a_2_0 x_3) (* b_2_0 y_3) c_2_0) 0.0)
                (< (+ (* a_2_0 3.799) (* b_2_0 (- 0.201)) c_2_0) 0.0) (< (+ (* a_2_0 3.799) (* b_2_0 4.201) c_2_0) 0.0)
                (< (+ (* a_2_0 6.201) (* b_2_0 (- 0.201)) c_2_0) 0.0) (< (+ (* a_2_0 6.201) (* b_2_0 4.201) c_2_0) 0.0)) :named free_2_0))
(assert (! (and (> (+ (* a_3_0 x_3) (* b_3_0 y_3) c_3_0) 0.0) (> (+ (* a_3_0 x_4) (* b_3_0 y_4) c_3_0) 0.0)
                (< (+ (* a_3_0 3.799) (* b_3_0 (- 0.201)) c_3_0) 0.0) (< (+ (* a_3_0 3.799) (* b_3_0 4.201) c_3_0) 0.0)
                (< (+ (* a_3_0 6.201) (* b_3_0 (- 0.201)) c_3_0) 0.0) (< (+ (* a_3_0 6.201) (* b_3_0 4.201) c_3_0) 0.0)) :named free_3_0))

(check-sat)
(get-value (x_0 y_0 x_1 y_1 x_2 y_2 x_3 y_3 x_4 y_4))
(exit)
