# Integrators of vectors.  Used by test_blocks_vector_integrator.
#   ramp:  x' = [1, -1, 0.5], x0 = [1, 2, 3]    x = x0 + u t
#   fan:   x' = [2, 3], x0 = 5 (one number for both)   x = 5 + u t
#   decay: x' = -diag(1, 2) x, x0 = [1, -2]      x = (e^-t, -2 e^-2t)
#   shrink: x' = -0.5 x (a scalar gain on a vector), x0 = [2, -4]
#          x = x0 e^(-t/2)
simulation:
  stop: 2
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-12
blocks:
  slopes: {type: constant, value: [1, -1, 0.5]}
  pair: {type: constant, value: [2, 3]}
  ramp: {type: integrator, x0: [1, 2, 3]}
  fan: {type: integrator, x0: 5}
  rates: {type: gain, gain: [[-1, 0], [0, -2]]}
  decay: {type: integrator, x0: [1, -2]}
  half: {type: gain, gain: -0.5}
  shrink: {type: integrator, x0: [2, -4]}
  sc: {type: scope, inputs: 4}
connections:
  - {from: slopes, to: ramp}
  - {from: pair, to: fan}
  - {from: decay, to: [rates, sc.3]}
  - {from: rates, to: decay}
  - {from: ramp, to: sc.1}
  - {from: fan, to: sc.2}
  - {from: shrink, to: [half, sc.4]}
  - {from: half, to: shrink}
