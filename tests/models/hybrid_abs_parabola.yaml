# |t^2 / 2| integrated over [0, 10]: t^2 / 2 starts at 0 with a zero slope
# too, so the look ahead along the derivative at the start sees 0 again
# and only abs's initial + mode says which way it goes: t^3 / 6 (and
# never negative).  test_hybrid_abs_sine.
simulation:
  stop: 10
  rtol: 1e-12
  atol: 1e-14
  output_interval: 0.1
blocks:
  one:
    type: constant
    value: 1
  ramp:
    type: integrator
  parabola:
    type: integrator
  flat:
    type: abs
  flat_area:
    type: integrator
  sc:
    type: scope
    inputs: 2
connections:
  - from: one
    to: ramp
  - from: ramp
    to: parabola
  - from: parabola
    to: flat
  - from: flat
    to: [flat_area, sc.1]
  - from: flat_area
    to: sc.2
