# No simulation section: every default of the README's format.  Stop 10,
# the output grid (stop - start)/1000 = 0.01, rtol 1e-6 and atol 1e-9,
# the steady window the last quarter.  x'' + 0.4 x' + 4 x = 0 from
# x(0) = 1, and the clock.  Used by test_engine_defaults.
blocks:
  accel: {type: sum, signs: "--"}
  spring: {type: gain, gain: 4}
  damper: {type: gain, gain: 0.4}
  v: {type: integrator}
  x: {type: integrator, x0: 1}
  clk: {type: clock}
  sc: {type: scope, inputs: 2}
connections:
  - {from: accel, to: v}
  - {from: v, to: [x, damper]}
  - {from: x, to: [spring, sc.1]}
  - {from: clk, to: sc.2}
  - {from: spring, to: accel.1}
  - {from: damper, to: accel.2}
