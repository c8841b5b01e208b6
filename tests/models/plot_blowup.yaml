# x' = x^2, x(0) = 1: x = 1/(1 - t) blows up at t = 1, so the run fails
# and its scope's file is x.partial.csv.  Used by test_plot_partial.
simulation:
  stop: 2
  output_interval: 0.01
  max_steps: 2000
blocks:
  x: {type: integrator, x0: 1}
  sq: {type: product, ops: "**"}
  growth: {type: scope}
connections:
  - {from: x, to: [sq.1, sq.2, growth]}
  - {from: sq, to: x}
