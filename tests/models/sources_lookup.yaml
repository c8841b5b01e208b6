# sin t through three lookup tables, each integrated over one period
# (test_sources_lookup): `clip` with three breakpoints (slopes 2 and 4
# inside, clipped to -1 and 2 outside), `linear` with two (2u
# everywhere, extrapolated), and `linear` with the first table's three
# (each end segment continued: 2u below 0, 4u above).  Every breakpoint the input crosses is a
# zero crossing, so each integral is exact to the solver's tolerance.
simulation:
  stop: 2*pi
  output_interval: 0.01
  rtol: 1e-12
  atol: 1e-14
blocks:
  u: {type: sine, frequency: 1}
  clipped: {type: lookup_table, breakpoints: [-0.5, 0, 0.5], values: [-1, 0, 2]}
  straight: {type: lookup_table, breakpoints: [0, 0.5], values: [0, 1], extrapolation: linear}
  bent: {type: lookup_table, breakpoints: [-0.5, 0, 0.5], values: [-1, 0, 2],
         extrapolation: linear}
  i_clipped: {type: integrator}
  i_straight: {type: integrator}
  i_bent: {type: integrator}
  sc: {type: scope, inputs: 7}
connections:
  - {from: u, to: [clipped, straight, bent, sc.1]}
  - {from: clipped, to: [i_clipped, sc.2]}
  - {from: straight, to: [i_straight, sc.3]}
  - {from: i_clipped, to: sc.4}
  - {from: i_straight, to: sc.5}
  - {from: bent, to: [i_bent, sc.6]}
  - {from: i_bent, to: sc.7}
