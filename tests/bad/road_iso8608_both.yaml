# expect: 3:51: block 'road' (road_iso8608): give a class or a roughness Gd(n0), not both
blocks:
  road: {type: road_iso8608, class: D, roughness: 1e-3, speed: 20}
  sc: {type: scope}
connections:
  - {from: road.height, to: sc}
