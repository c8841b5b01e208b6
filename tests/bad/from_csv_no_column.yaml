# expect: 6:13: block 'road' (from_csv): 'include/road_profile.csv' has no column 'heigth' (did you mean 'height'?)
blocks:
  road:
    type: from_csv
    file: include/road_profile.csv
    column: heigth
    distance_column: x
    speed: 10
  sc: {type: scope}
connections:
  - {from: road, to: sc}
