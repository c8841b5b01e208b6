# expect: 5:3: algebraic loop: pi -> err -> pi (every block on it passes its input straight to its output; break it with a block whose output depends on its state only, such as an integrator)
blocks:
  u:
    type: constant
  err:
    type: sum
    signs: "+-"
  pi:
    type: discrete_transfer_function
    sample_time: 0.1
    num: [1.5, -1]
    den: [1, -1]
  sc:
    type: scope
connections:
  - from: u
    to: err.1
  - from: err
    to: [pi, sc]
  - from: pi
    to: err.2
