# expect: 5:3: algebraic loop: ss -> err -> ss (every block on it passes its input straight to its output; break it with a block whose output depends on its state only, such as an integrator)
blocks:
  u:
    type: constant
  err:
    type: sum
    signs: "+-"
  ss:
    type: discrete_state_space
    sample_time: 0.1
    A: 0.5
    B: 1
    C: 1
    D: 0.2
  sc:
    type: scope
connections:
  - from: u
    to: err.1
  - from: err
    to: [ss, sc]
  - from: ss
    to: err.2
