# expect: 3:37: block 'road' (road_iso8608): class must be an ISO 8608 road class, A to H, not 'J'
blocks:
  road: {type: road_iso8608, class: J, speed: 10}
  sc: {type: scope}
connections:
  - {from: road.height, to: sc}
