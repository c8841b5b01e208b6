# x' = x^2, x(0) = 1: x = 1/(1 - t) blows up at t = 1, so the solver must fail.
simulation:
  stop: 2
  output_interval: 0.01
  max_steps: 2000
  rtol: 1e-9
  atol: 1e-12
blocks:
  x:
    type: integrator
    x0: 1
  sq:
    type: product
    ops: "**"
  sc:
    type: scope
connections:
  - from: x
    to: [sq.1, sq.2, sc]
  - from: sq
    to: x
