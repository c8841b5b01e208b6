# expect: 5:11: block 'road' (from_csv): cannot read 'include/road_profil.csv': No such file or directory
blocks:
  road:
    type: from_csv
    file: include/road_profil.csv
    column: height
  sc: {type: scope}
connections:
  - {from: road, to: sc}
