# The clock into a scope over [0, 4] on a 0.01 s grid, the steady window
# the last `frac` of the run.  Used by test_engine_steady_fraction:
# amplitude = 4 frac / 2, rms over the window's grid points.
parameters:
  frac: 0.25
simulation:
  stop: 4
  output_interval: 0.01
  steady_fraction: frac
blocks:
  clk: {type: clock}
  sc: {type: scope}
connections:
  - {from: clk, to: sc}
