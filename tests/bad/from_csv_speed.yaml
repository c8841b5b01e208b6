# expect: 7:22: block 'road' (from_csv): distance_column needs a speed (m/s) to turn distances into times
blocks:
  road:
    type: from_csv
    file: include/road_profile.csv
    column: height
    distance_column: x
  sc: {type: scope}
connections:
  - {from: road, to: sc}
