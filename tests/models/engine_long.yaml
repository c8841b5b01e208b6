# A run that takes long enough to be interrupted (Ctrl-C tests).
simulation:
  stop: 1e4
  output_interval: 0.01
  max_step: 1e-4
  rtol: 1e-10
  atol: 1e-12
blocks:
  src:
    type: sine
    frequency: 3
  x:
    type: integrator
  sc:
    type: scope
connections:
  - from: src
    to: x
  - from: x
    to: sc
