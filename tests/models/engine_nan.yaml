# 0/0 feeds an integrator: the solver must stop and name the block.
simulation: {stop: 2}
blocks:
  zero: {type: constant, value: 0}
  ratio: {type: product, ops: "*/"}
  x: {type: integrator}
  sc: {type: scope}
connections:
  - {from: zero, to: [ratio.1, ratio.2]}
  - {from: ratio, to: x}
  - {from: x, to: sc}
