# expect: 7:13: block 'i' (discrete_integrator): method must be forward_euler, backward_euler or trapezoidal, not 'euler'
blocks:
  u: {type: sine}
  i:
    type: discrete_integrator
    sample_time: 0.01
    method: euler
  sc: {type: scope}
connections:
  - {from: u, to: i}
  - {from: i, to: sc}
# schema: invalid
