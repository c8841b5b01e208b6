# expect: 7:18: block 'road' (from_csv): 'include/road_profile.csv' has no column 'time' (its columns: x [m], height [m])
blocks:
  road:
    type: from_csv
    file: include/road_profile.csv
    column: height
    time_column: time
  sc: {type: scope}
connections:
  - {from: road, to: sc}
