# A step from 0.5 to 2 at t = 0.5 through an integrator: a ramp of slope
# 0.5, then of slope 2, with the corner exactly at 0.5.  Used by
# test_blocks_step_corner.
simulation:
  start: 0
  stop: 1
  method: bdf
  rtol: 1e-10
  atol: 1e-12
  max_step: 0
  output_interval: 0.01
blocks:
  u:
    type: step
    time: 0.5
    initial: 0.5
    final: 2
  ramp:
    type: integrator
  sc:
    type: scope
    inputs: 2
connections:
  - from: u
    to: [ramp, sc.1]
  - from: ramp
    to: sc.2
