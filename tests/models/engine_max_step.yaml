# x' = 1 over 10 s: CVODE would take a handful of steps, but max_step h
# bounds every step, so there are at least 10/h.  Used by
# test_engine_max_step (h = 0.05, and h = 0: unlimited); with n = 10
# CVODE steps allowed between output times (20 are needed) it fails.
parameters:
  h: 0.05
  n: 100000
simulation:
  stop: 10
  output_interval: 1
  max_step: h
  max_steps: n
blocks:
  one: {type: constant}
  x: {type: integrator}
  sc: {type: scope}
connections:
  - {from: one, to: x}
  - {from: x, to: sc}
