# a' = -sat(a) - sat(b), b' = -sat(a) under KLU: the saturations give no
# partials, so the columns a and b are differenced, and as both are in
# a's row they take two colours (Curtis, Powell and Reid).
# test_jacobian_colours.
simulation:
  stop: 1
  output_interval: 0.1
  linear_solver: klu
blocks:
  a:
    type: integrator
    x0: 0.2
  b:
    type: integrator
    x0: 0.1
  sa:
    type: saturation
  sb:
    type: saturation
  both:
    type: sum
    signs: "--"
  minus:
    type: gain
    gain: -1
  sc:
    type: scope
connections:
  - from: a
    to: [sa, sc]
  - from: b
    to: sb
  - from: sa
    to: [both.1, minus]
  - from: sb
    to: both.2
  - from: both
    to: a
  - from: minus
    to: b
