# 5 s of an ISO 8608 class C road at 50 km/h (test_sources_iso8608): its
# rate integrated back to its height; the same seed twice is the same
# road bit for bit, another seed (-p seed=4) another.
parameters:
  V: 50/3.6           # m/s
  seed: 3
simulation:
  stop: 5
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-13
blocks:
  road: {type: road_iso8608, class: C, speed: V, seed: seed, length: 200}
  from_rate: {type: integrator}
  sc: {type: scope, inputs: 2}
connections:
  - {from: road.height, to: sc.1}
  - {from: road.rate, to: from_rate}
  - {from: from_rate, to: sc.2}
