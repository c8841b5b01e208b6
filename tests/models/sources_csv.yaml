# A CSV time series, linear and held, each integrated
# (test_sources_csv): the integral of the linear one is the trapezoids',
# of the held one the rectangles', exact to the solver's tolerance since
# every sample time is a time event; the linear one's rate integrates
# back to its value.
simulation:
  stop: 4
  output_interval: 0.05
  rtol: 1e-10
  atol: 1e-12
blocks:
  lin:  {type: from_csv, file: sources_series.csv, column: height, outputs: [value, rate]}
  held: {type: from_csv, file: sources_series.csv, column: height, interpolation: hold}
  i_lin:  {type: integrator}
  i_rate: {type: integrator, x0: 1}
  i_held: {type: integrator}
  sc: {type: scope, inputs: 6}
connections:
  - {from: lin.value, to: [i_lin, sc.1]}
  - {from: lin.rate, to: [i_rate, sc.2]}
  - {from: held, to: [i_held, sc.3]}
  - {from: i_lin, to: sc.4}
  - {from: i_rate, to: sc.5}
  - {from: i_held, to: sc.6}
