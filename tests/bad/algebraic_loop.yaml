# expect: 5:3: algebraic loop: k -> err -> k (every block on it passes its input straight to its output; break it with a block whose output depends on its state only, such as an integrator)
blocks:
  u:
    type: constant
  err:
    type: sum
    signs: "+-"
  k:
    type: gain
    gain: 2
  sc:
    type: scope
connections:
  - from: u
    to: err.1
  - from: err
    to: [k, sc]
  - from: k
    to: err.2
