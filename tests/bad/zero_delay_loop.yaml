# expect: 5:3: algebraic loop: now -> err -> now (every block on it passes its input straight to its output; break it with a block whose output depends on its state only, such as an integrator)
blocks:
  u:
    type: constant
  err:
    type: sum
    signs: "+-"
  now:
    type: transport_delay
    delay: 0
  sc:
    type: scope
connections:
  - from: u
    to: err.1
  - from: err
    to: [now, sc]
  - from: now
    to: err.2
