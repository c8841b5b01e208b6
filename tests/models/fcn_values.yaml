# fcn values against closed forms (test_fcn_values): u1 = sin 2t, u2 =
# [1.5, -2] and the parameter k = 3 in scope:
#   f[1] = k u1^2 + sin t           = 3 sin^2 2t + sin t
#   f[2] = u2[2] u1 + t             = -2 sin 2t + t
#   f[3..4] = k u2 + u1             = [4.5, -6] + sin 2t   (elementwise)
#   g = k*t (no input, a source)
parameters:
  k: 3
simulation:
  stop: 2
  output_interval: 0.25
blocks:
  s: {type: sine, frequency: 2}
  v: {type: constant, value: [1.5, -2]}
  f:
    type: fcn
    inputs: 2
    expression: ["k*u1^2 + sin(t)", "u2[2]*u1 + t", "k*u2 + u1"]
  g: {type: fcn, inputs: 0, expression: "k*t"}
  sc: {type: scope, inputs: 2}
connections:
  - {from: s, to: f.1}
  - {from: v, to: f.2}
  - {from: f, to: sc.1}
  - {from: g, to: sc.2}
