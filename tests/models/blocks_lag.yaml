# First-order lag 1/(tau s + 1) driven by a unit step at t = 0:
# y = 1 - exp(-t/tau).  Used by test_blocks_lag and test_blocks_override.
parameters:
  tau: 0.5
simulation:
  start: 0
  stop: 4
  method: bdf
  rtol: 1e-10
  atol: 1e-12
  max_step: 0
  output_interval: 0.01
blocks:
  u:
    type: step
    time: 0
  lag:
    type: transfer_function
    num: [1]
    den: "tau*s + 1"
  sc:
    type: scope
connections:
  - from: u
    to: lag
  - from: lag
    to: sc
