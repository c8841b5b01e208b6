# expect: 4:9: simulation: stop must be after start
simulation:
  start: 5
  stop: 1
blocks:
  u:
    type: constant
  sc:
    type: scope
connections:
  - from: u
    to: sc
