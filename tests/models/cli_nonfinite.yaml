# Values that are not finite, and a warning, for test_cli_run_json_null:
# 1/0 into a scope (inf; its amplitude inf - inf is NaN) beside a
# constant 1, and a block wired to nothing (a load-time warning).
simulation: {stop: 1, output_interval: 0.1}
blocks:
  zero: {type: constant, value: 0}
  one: {type: constant, value: 1}
  inv: {type: product, ops: "/"}
  sc: {type: scope, inputs: 2}
  lonely: {type: constant}
connections:
  - {from: zero, to: inv}
  - {from: inv, to: sc.1}
  - {from: one, to: sc.2}
