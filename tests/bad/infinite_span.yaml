# expect: 4:9: simulation: stop - start must be a finite time
simulation:
  start: -1e308
  stop: 1e308
blocks:
  c: {type: clock}
  sc: {type: scope}
connections:
  - {from: c, to: sc}
