# A sine 0.25 + 1.5 sin(2 pi t) and the clock into one scope, on a grid of
# 0.0025 s so that the extrema (t = 0.25 + k/2) are grid points.  Used by
# test_sinks_scope.  The steady window is the last quarter, [3, 4]: one
# whole period.
simulation:
  start: 0
  stop: 4
  rtol: 1e-10
  atol: 1e-12
  output_interval: 0.0025
  steady_fraction: 0.25
blocks:
  src: {type: sine, amplitude: 1.5, frequency: 2*pi, bias: 0.25}
  clk: {type: clock}
  sc: {type: scope, inputs: 2}
connections:
  - from: src
    to: sc.in1
  - from: clk
    to: sc.in2
