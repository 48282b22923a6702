(set-option :produce-models true)
(set-info :smt-lib-version 2.6)
(set-logic QF_LRA)
(set-info :source |Autonav an-encode: safe way-point path among axis-aligned obstacles (obstacles.csv), encoding lra-faces|)
(set-info :status unknown)
; autonav: encoding=lra-faces steps=2 start=1,1 goal=9,1 max_step=3 inflate=0.2 margin=0.001 bounds=0,0,10,10 obstacles=2
; Safe way-point path for a disc of radius 0.2 m, kept 0.001 m further from obstacles,
; from (1, 1) to (9, 1) in 2 moves of less than 3 m along each axis, among 2 obstacles of obstacles.csv.
; Counts: 6 variables, 9 assertions, 36 atoms (comparisons, each occurrence once).
; Constraints: 0 of 4 (segment, obstacle) pairs after reachability pruning.
; Warning: the goal is 8 m away along one axis but 2 moves of less than 3 m cover less than 6 m: the formula is unsatisfiable (raise --steps).

; ---- Way-points ----
; (x_t, y_t) is the robot's centre at way-point t = 0..2; the path is the polyline through them.
(declare-const x_0 Real)
(declare-const y_0 Real)
(declare-const x_1 Real)
(declare-const y_1 Real)
(declare-const x_2 Real)
(declare-const y_2 Real)

; ---- Init ----
; The path starts at the start.
(assert (! (and (= x_0 1.0) (= y_0 1.0)) :named init))

; ---- Goal ----
; Some way-point is the goal, and once reached the robot stays there (so x_2, y_2 is the goal in every model).
(assert (! (or (and (= x_0 9.0) (= y_0 1.0)) (and (= x_1 9.0) (= y_1 1.0)) (and (= x_2 9.0) (= y_2 1.0))) :named goal))
(assert (! (=> (and (= x_0 9.0) (= y_0 1.0)) (and (= x_1 9.0) (= y_1 1.0))) :named stay_0))
(assert (! (=> (and (= x_1 9.0) (= y_1 1.0)) (and (= x_2 9.0) (= y_2 1.0))) :named stay_1))

; ---- Mov ----
; Each move is shorter than max_step = 3 m along both axes: |x_{t+1} - x_t| < v and |y_{t+1} - y_t| < v.
(assert (! (and (< (- x_1 x_0) 3.0) (< (- x_0 x_1) 3.0) (< (- y_1 y_0) 3.0) (< (- y_0 y_1) 3.0)) :named mov_0))
(assert (! (and (< (- x_2 x_1) 3.0) (< (- x_1 x_2) 3.0) (< (- y_2 y_1) 3.0) (< (- y_1 y_2) 3.0)) :named mov_1))

; ---- Bounds ----
; Every way-point keeps the robot's disc inside the map 0,0,10,10: the map shrunk by inflate + margin = 0.201 m.
(assert (! (and (>= x_0 0.201) (<= x_0 9.799) (>= y_0 0.201) (<= y_0 9.799)) :named bounds_0))
(assert (! (and (>= x_1 0.201) (<= x_1 9.799) (>= y_1 0.201) (<= y_1 9.799)) :named bounds_1))
(assert (! (and (>= x_2 0.201) (<= x_2 9.799) (>= y_2 0.201) (<= y_2 9.799)) :named bounds_2))

; ---- Obstacles ----
; free_t_k: segment t, from way-point t to t+1, lies beyond one face of obstacle k
; inflated by inflate + margin: both end points left of it, right, below or above.
; obstacle 0: x in [3.799, 6.201], y in [-0.201, 6.201]
; obstacle 1: x in [1.799, 3.201], y in [6.799, 8.201]
; Pruned: 4 of 4 pairs whose segment cannot reach the obstacle (L-inf distance t*v from the start and (M-t)*v from the goal).

(check-sat)
(get-value (x_0 y_0 x_1 y_1 x_2 y_2))
(exit)
