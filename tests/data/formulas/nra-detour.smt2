(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_NRA)
(set-info :source |Autonav an-encode: safe way-point path among axis-aligned obstacles (obstacles.csv), encoding nra-paper|)
(set-info :status unknown)
; autonav: encoding=nra-paper steps=6 start=1,1 goal=9,1 max_step=3 inflate=0.2 margin=0.001 bounds=0,0,10,10 obstacles=2
; Safe way-point path for a disc of radius 0.2 m, kept 0.001 m further from obstacles,
; from (1, 1) to (9, 1) in 6 moves of less than 3 m along each axis, among 2 obstacles of obstacles.csv.
; Counts: 50 variables, 33 assertions, 164 atoms (comparisons, each occurrence once).
; Constraints: 12 of 12 (segment, obstacle) pairs (no pruning).

; ---- Way-points ----
; (x_t, y_t) is the robot's centre at way-point t = 0..6; the path is the polyline through them.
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
(declare-const x_5 Real)
(declare-const y_5 Real)
(declare-const x_6 Real)
(declare-const y_6 Real)

; ---- Init ----
; The path starts at the start.
(assert (! (and (= x_0 1.0) (= y_0 1.0)) :named init))

; ---- Goal ----
; Some way-point is the goal, and once reached the robot stays there (so x_6, y_6 is the goal in every model).
(assert (! (or (and (= x_0 9.0) (= y_0 1.0)) (and (= x_1 9.0) (= y_1 1.0)) (and (= x_2 9.0) (= y_2 1.0)) (and (= x_3 9.0) (= y_3 1.0)) (and (= x_4 9.0) (= y_4 1.0)) (and (= x_5 9.0) (= y_5 1.0)) (and (= x_6 9.0) (= y_6 1.0))) :named goal))
(assert (! (=> (and (= x_0 9.0) (= y_0 1.0)) (and (= x_1 9.0) (= y_1 1.0))) :named stay_0))
(assert (! (=> (and (= x_1 9.0) (= y_1 1.0)) (and (= x_2 9.0) (= y_2 1.0))) :named stay_1))
(assert (! (=> (and (= x_2 9.0) (= y_2 1.0)) (and (= x_3 9.0) (= y_3 1.0))) :named stay_2))
(assert (! (=> (and (= x_3 9.0) (= y_3 1.0)) (and (= x_4 9.0) (= y_4 1.0))) :named stay_3))
(assert (! (=> (and (= x_4 9.0) (= y_4 1.0)) (and (= x_5 9.0) (= y_5 1.0))) :named stay_4))
(assert (! (=> (and (= x_5 9.0) (= y_5 1.0)) (and (= x_6 9.0) (= y_6 1.0))) :named stay_5))

; ---- Mov ----
; Each move is shorter than max_step = 3 m along both axes: |x_{t+1} - x_t| < v and |y_{t+1} - y_t| < v.
(assert (! (and (< (- x_1 x_0) 3.0) (< (- x_0 x_1) 3.0) (< (- y_1 y_0) 3.0) (< (- y_0 y_1) 3.0)) :named mov_0))
(assert (! (and (< (- x_2 x_1) 3.0) (< (- x_1 x_2) 3.0) (< (- y_2 y_1) 3.0) (< (- y_1 y_2) 3.0)) :named mov_1))
(assert (! (and (< (- x_3 x_2) 3.0) (< (- x_2 x_3) 3.0) (< (- y_3 y_2) 3.0) (< (- y_2 y_3) 3.0)) :named mov_2))
(assert (! (and (< (- x_4 x_3) 3.0) (< (- x_3 x_4) 3.0) (< (- y_4 y_3) 3.0) (< (- y_3 y_4) 3.0)) :named mov_3))
(assert (! (and (< (- x_5 x_4) 3.0) (< (- x_4 x_5) 3.0) (< (- y_5 y_4) 3.0) (< (- y_4 y_5) 3.0)) :named mov_4))
(assert (! (and (< (- x_6 x_5) 3.0) (< (- x_5 x_6) 3.0) (< (- y_6 y_5) 3.0) (< (- y_5 y_6) 3.0)) :named mov_5))

; ---- Bounds ----
; Every way-point keeps the robot's disc inside the map 0,0,10,10: the map shrunk by inflate + margin = 0.201 m.
(assert (! (and (>= x_0 0.201) (<= x_0 9.799) (>= y_0 0.201) (<= y_0 9.799)) :named bounds_0))
(assert (! (and (>= x_1 0.201) (<= x_1 9.799) (>= y_1 0.201) (<= y_1 9.799)) :named bounds_1))
(assert (! (and (>= x_2 0.201) (<= x_2 9.799) (>= y_2 0.201) (<= y_2 9.799)) :named bounds_2))
(assert (! (and (>= x_3 0.201) (<= x_3 9.799) (>= y_3 0.201) (<= y_3 9.799)) :named bounds_3))
(assert (! (and (>= x_4 0.201) (<= x_4 9.799) (>= y_4 0.201) (<= y_4 9.799)) :named bounds_4))
(assert (! (and (>= x_5 0.201) (<= x_5 9.799) (>= y_5 0.201) (<= y_5 9.799)) :named bounds_5))
(assert (! (and (>= x_6 0.201) (<= x_6 9.799) (>= y_6 0.201) (<= y_6 9.799)) :named bounds_6))

; ---- Obs_freepath ----
; free_t_k: the line a_t_k*x + b_t_k*y + c_t_k = 0 has both end points of segment t
; strictly on its positive side and the four corners of obstacle k, inflated by
; inflate + margin, strictly on its negative side.
; obstacle 0: x in [3.799, 6.201], y in [-0.201, 6.201]
; obstacle 1: x in [1.799, 3.201], y in [6.799, 8.201]
(declare-const a_0_0 Real)
(declare-const b_0_0 Real)
(declare-const c_0_0 Real)
(declare-const a_0_1 Real)
(declare-const b_0_1 Real)
(declare-const c_0_1 Real)
(declare-const a_1_0 Real)
(declare-const b_1_0 Real)
(declare-const c_1_0 Real)
(declare-const a_1_1 Real)
(declare-const b_1_1 Real)
(declare-const c_1_1 Real)
(declare-const a_2_0 Real)
(declare-const b_2_0 Real)
(declare-const c_2_0 Real)
(declare-const a_2_1 Real)
(declare-const b_2_1 Real)
(declare-const c_2_1 Real)
(declare-const a_3_0 Real)
(declare-const b_3_0 Real)
(declare-const c_3_0 Real)
(declare-const a_3_1 Real)
(declare-const b_3_1 Real)
(declare-const c_3_1 Real)
(declare-const a_4_0 Real)
(declare-const b_4_0 Real)
(declare-const c_4_0 Real)
(declare-const a_4_1 Real)
(declare-const b_4_1 Real)
(declare-const c_4_1 Real)
(declare-const a_5_0 Real)
(declare-const b_5_0 Real)
(declare-const c_5_0 Real)
(declare-const a_5_1 Real)
(declare-const b_5_1 Real)
(declare-const c_5_1 Real)
(assert (! (and (> (+ (* a_0_0 x_0) (* b_0_0 y_0) c_0_0) 0.0) (> (+ (* a_0_0 x_1) (* b_0_0 y_1) c_0_0) 0.0) (< (+ (* a_0_0 3.799) (* b_0_0 (- 0.201)) c_0_0) 0.0) (< (+ (* a_0_0 3.799) (* b_0_0 6.201) c_0_0) 0.0) (< (+ (* a_0_0 6.201) (* b_0_0 (- 0.201)) c_0_0) 0.0) (< (+ (* a_0_0 6.201) (* b_0_0 6.201) c_0_0) 0.0)) :named free_0_0))
(assert (! (and (> (+ (* a_0_1 x_0) (* b_0_1 y_0) c_0_1) 0.0) (> (+ (* a_0_1 x_1) (* b_0_1 y_1) c_0_1) 0.0) (< (+ (* a_0_1 1.799) (* b_0_1 6.799) c_0_1) 0.0) (< (+ (* a_0_1 1.799) (* b_0_1 8.201) c_0_1) 0.0) (< (+ (* a_0_1 3.201) (* b_0_1 6.799) c_0_1) 0.0) (< (+ (* a_0_1 3.201) (* b_0_1 8.201) c_0_1) 0.0)) :named free_0_1))
(assert (! (and (> (+ (* a_1_0 x_1) (* b_1_0 y_1) c_1_0) 0.0) (> (+ (* a_1_0 x_2) (* b_1_0 y_2) c_1_0) 0.0) (< (+ (* a_1_0 3.799) (* b_1_0 (- 0.201)) c_1_0) 0.0) (< (+ (* a_1_0 3.799) (* b_1_0 6.201) c_1_0) 0.0) (< (+ (* a_1_0 6.201) (* b_1_0 (- 0.201)) c_1_0) 0.0) (< (+ (* a_1_0 6.201) (* b_1_0 6.201) c_1_0) 0.0)) :named free_1_0))
(assert (! (and (> (+ (* a_1_1 x_1) (* b_1_1 y_1) c_1_1) 0.0) (> (+ (* a_1_1 x_2) (* b_1_1 y_2) c_1_1) 0.0) (< (+ (* a_1_1 1.799) (* b_1_1 6.799) c_1_1) 0.0) (< (+ (* a_1_1 1.799) (* b_1_1 8.201) c_1_1) 0.0) (< (+ (* a_1_1 3.201) (* b_1_1 6.799) c_1_1) 0.0) (< (+ (* a_1_1 3.201) (* b_1_1 8.201) c_1_1) 0.0)) :named free_1_1))
(assert (! (and (> (+ (* a_2_0 x_2) (* b_2_0 y_2) c_2_0) 0.0) (> (+ (* a_2_0 x_3) (* b_2_0 y_3) c_2_0) 0.0) (< (+ (* a_2_0 3.799) (* b_2_0 (- 0.201)) c_2_0) 0.0) (< (+ (* a_2_0 3.799) (* b_2_0 6.201) c_2_0) 0.0) (< (+ (* a_2_0 6.201) (* b_2_0 (- 0.201)) c_2_0) 0.0) (< (+ (* a_2_0 6.201) (* b_2_0 6.201) c_2_0) 0.0)) :named free_2_0))
(assert (! (and (> (+ (* a_2_1 x_2) (* b_2_1 y_2) c_2_1) 0.0) (> (+ (* a_2_1 x_3) (* b_2_1 y_3) c_2_1) 0.0) (< (+ (* a_2_1 1.799) (* b_2_1 6.799) c_2_1) 0.0) (< (+ (* a_2_1 1.799) (* b_2_1 8.201) c_2_1) 0.0) (< (+ (* a_2_1 3.201) (* b_2_1 6.799) c_2_1) 0.0) (< (+ (* a_2_1 3.201) (* b_2_1 8.201) c_2_1) 0.0)) :named free_2_1))
(assert (! (and (> (+ (* a_3_0 x_3) (* b_3_0 y_3) c_3_0) 0.0) (> (+ (* a_3_0 x_4) (* b_3_0 y_4) c_3_0) 0.0) (< (+ (* a_3_0 3.799) (* b_3_0 (- 0.201)) c_3_0) 0.0) (< (+ (* a_3_0 3.799) (* b_3_0 6.201) c_3_0) 0.0) (< (+ (* a_3_0 6.201) (* b_3_0 (- 0.201)) c_3_0) 0.0) (< (+ (* a_3_0 6.201) (* b_3_0 6.201) c_3_0) 0.0)) :named free_3_0))
(assert (! (and (> (+ (* a_3_1 x_3) (* b_3_1 y_3) c_3_1) 0.0) (> (+ (* a_3_1 x_4) (* b_3_1 y_4) c_3_1) 0.0) (< (+ (* a_3_1 1.799) (* b_3_1 6.799) c_3_1) 0.0) (< (+ (* a_3_1 1.799) (* b_3_1 8.201) c_3_1) 0.0) (< (+ (* a_3_1 3.201) (* b_3_1 6.799) c_3_1) 0.0) (< (+ (* a_3_1 3.201) (* b_3_1 8.201) c_3_1) 0.0)) :named free_3_1))
(assert (! (and (> (+ (* a_4_0 x_4) (* b_4_0 y_4) c_4_0) 0.0) (> (+ (* a_4_0 x_5) (* b_4_0 y_5) c_4_0) 0.0) (< (+ (* a_4_0 3.799) (* b_4_0 (- 0.201)) c_4_0) 0.0) (< (+ (* a_4_0 3.799) (* b_4_0 6.201) c_4_0) 0.0) (< (+ (* a_4_0 6.201) (* b_4_0 (- 0.201)) c_4_0) 0.0) (< (+ (* a_4_0 6.201) (* b_4_0 6.201) c_4_0) 0.0)) :named free_4_0))
(assert (! (and (> (+ (* a_4_1 x_4) (* b_4_1 y_4) c_4_1) 0.0) (> (+ (* a_4_1 x_5) (* b_4_1 y_5) c_4_1) 0.0) (< (+ (* a_4_1 1.799) (* b_4_1 6.799) c_4_1) 0.0) (< (+ (* a_4_1 1.799) (* b_4_1 8.201) c_4_1) 0.0) (< (+ (* a_4_1 3.201) (* b_4_1 6.799) c_4_1) 0.0) (< (+ (* a_4_1 3.201) (* b_4_1 8.201) c_4_1) 0.0)) :named free_4_1))
(assert (! (and (> (+ (* a_5_0 x_5) (* b_5_0 y_5) c_5_0) 0.0) (> (+ (* a_5_0 x_6) (* b_5_0 y_6) c_5_0) 0.0) (< (+ (* a_5_0 3.799) (* b_5_0 (- 0.201)) c_5_0) 0.0) (< (+ (* a_5_0 3.799) (* b_5_0 6.201) c_5_0) 0.0) (< (+ (* a_5_0 6.201) (* b_5_0 (- 0.201)) c_5_0) 0.0) (< (+ (* a_5_0 6.201) (* b_5_0 6.201) c_5_0) 0.0)) :named free_5_0))
(assert (! (and (> (+ (* a_5_1 x_5) (* b_5_1 y_5) c_5_1) 0.0) (> (+ (* a_5_1 x_6) (* b_5_1 y_6) c_5_1) 0.0) (< (+ (* a_5_1 1.799) (* b_5_1 6.799) c_5_1) 0.0) (< (+ (* a_5_1 1.799) (* b_5_1 8.201) c_5_1) 0.0) (< (+ (* a_5_1 3.201) (* b_5_1 6.799) c_5_1) 0.0) (< (+ (* a_5_1 3.201) (* b_5_1 8.201) c_5_1) 0.0)) :named free_5_1))

(check-sat)
(get-value (x_0 y_0 x_1 y_1 x_2 y_2 x_3 y_3 x_4 y_4 x_5 y_5 x_6 y_6))
(exit)
