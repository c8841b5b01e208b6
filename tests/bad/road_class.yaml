# expect: 3:37: block 'road' (road_iso8608): class must be "A", "B", "C", "D", "E", "F", "G" or "H", not 'J'
blocks:
  road: {type: road_iso8608, class: J, speed: 10}
  sc: {type: scope}
connections:
  - {from: road.height, to: sc}
# schema: invalid
