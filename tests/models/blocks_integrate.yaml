# Integrators of a constant, a sine and the clock, against their closed
# forms: 2.5 t, (1 - cos 2t)/2 and t^2/2.  Used by test_blocks_integrate.
simulation:
  start: 0
  stop: 5
  method: bdf
  rtol: 1e-10
  atol: 1e-12
  max_step: 0
  output_interval: 0.01
blocks:
  c:
    type: constant
    value: 2.5
  sn:
    type: sine
    frequency: 2
  clk:
    type: clock
  int_c:
    type: integrator
  int_s:
    type: integrator
  int_t:
    type: integrator
  sc:
    type: scope
    inputs: 3
connections:
  - from: c
    to: int_c
  - from: sn
    to: int_s
  - from: clk
    to: int_t
  - from: int_c
    to: sc.1
  - from: int_s
    to: sc.2
  - from: int_t
    to: sc.3
