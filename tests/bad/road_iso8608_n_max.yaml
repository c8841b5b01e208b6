# expect: 3:72: block 'road' (road_iso8608): n_max must be above n_min (0.011) and at most 1/(4 spacing) = 1.25 cycles/m (four samples to its wavelength), not 2.83
blocks:
  road: {type: road_iso8608, class: D, speed: 20, spacing: 0.2, n_max: 2.83}
  sc: {type: scope}
connections:
  - {from: road.height, to: sc}
