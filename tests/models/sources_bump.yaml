# Two bumps under a wheel at 5 m/s (test_sources_bump): a half-sine 0.1 m
# high and 2 m long starting 1 m ahead, and a cosine (rounded) one 0.06 m
# high and 1.5 m long starting 4 m ahead.  Each rate integrates back to
# its height; each height integrates to the bump's area over V.
simulation:
  stop: 2
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-12
blocks:
  half: {type: road_bump, height: 0.1, length: 2, speed: 5, distance: 1}
  round: {type: road_bump, height: 0.06, length: 1.5, speed: 5, distance: 4, shape: cosine}
  half_from_rate: {type: integrator}
  round_from_rate: {type: integrator}
  half_area: {type: integrator}
  round_area: {type: integrator}
  sc: {type: scope, inputs: 8}
connections:
  - {from: half.height, to: [half_area, sc.1]}
  - {from: half.rate, to: [half_from_rate, sc.2]}
  - {from: round.height, to: [round_area, sc.3]}
  - {from: round.rate, to: [round_from_rate, sc.4]}
  - {from: half_from_rate, to: sc.5}
  - {from: round_from_rate, to: sc.6}
  - {from: half_area, to: sc.7}
  - {from: round_area, to: sc.8}
