# Two unit masses between springs (stiffness matrix [[2, -1], [-1, 2]])
# with a damper of 0.5 on the first only: the damping is not
# proportional, so the mode shapes are complex.  det(l^2 I + l C + K)
# = l^4 + 0.5 l^3 + 4 l^2 + l + 3, and the first row of
# (l^2 I + l C + K) v = 0 gives x2/x1 = l^2 + 0.5 l + 2.  The
# accelerations come from one gain matrix on [x1', x1, x2', x2].  For
# test_analysis_complex_modes; p1 and p2 are the initial positions.
parameters:
  p1: 1
  p2: 0
simulation: {stop: 1, output_interval: 0.01}
blocks:
  state: {type: mux, inputs: 4}
  accel:
    type: gain
    gain: [[-0.5, -2, 0, 1], [0, 1, 0, -2]]
  split: {type: demux}
  x1dot: {type: integrator}
  x1: {type: integrator, x0: p1}
  x2dot: {type: integrator}
  x2: {type: integrator, x0: p2}
connections:
  - {from: x1dot, to: [state.1, x1]}
  - {from: x1, to: state.2}
  - {from: x2dot, to: [state.3, x2]}
  - {from: x2, to: state.4}
  - {from: state, to: accel}
  - {from: accel, to: split}
  - {from: split.1, to: x1dot}
  - {from: split.2, to: x2dot}
