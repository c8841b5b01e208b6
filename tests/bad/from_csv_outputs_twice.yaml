# expect: 3:99: block 'road' (from_csv): outputs are value and rate, each at most once, not 'rate' twice
blocks:
  road: {type: from_csv, file: include/road_profile.csv, column: height, time_column: x, outputs: [rate, rate]}
  sc: {type: scope}
connections:
  - {from: road, to: sc}
