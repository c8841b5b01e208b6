# Column names: a width-2 signal and a scalar into one scope, named by the
# labels parameter, and the same signals into a scope that uses the
# drivers' names.  Used by test_sinks_scope_labels.
simulation:
  start: 0
  stop: 1
  output_interval: 0.1
blocks:
  k: {type: constant, value: [1, 2]}
  clk: {type: clock}
  named:
    type: scope
    inputs: 2
    labels: [one, two, time]
    file: named_columns.csv
  plain: {type: scope, inputs: 2}
connections:
  - from: k
    to: [named.in1, plain.in1]
  - from: clk
    to: [named.in2, plain.in2]
