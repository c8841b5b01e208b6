# expect: 5:11: block 'road' (from_csv): 'include/series_ragged.csv' row 3 has 2 fields, but the header has 3
blocks:
  road:
    type: from_csv
    file: include/series_ragged.csv
    column: height
  sc: {type: scope}
connections:
  - {from: road, to: sc}
