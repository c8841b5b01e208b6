# G(s) = 2/(s + 1)^3 from the constant u to g, for test_analysis_freqresp_cli:
# |G(j w)| = 2/(1 + w^2)^(3/2), phase -3 atan(w) -- past -180 degrees
# above w = sqrt(3), so only an unwrapped phase follows it.
simulation: {stop: 1, output_interval: 0.1}
blocks:
  u: {type: constant}
  g: {type: transfer_function, num: [2], den: "(s + 1)^3"}
  sc: {type: scope}
connections:
  - {from: u, to: g}
  - {from: g, to: sc}
