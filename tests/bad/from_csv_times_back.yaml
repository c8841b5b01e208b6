# expect: 5:11: block 'road' (from_csv): 'include/series_backwards.csv' row 5: t 0.4 is not after 0.5 in row 3: times must increase
blocks:
  road:
    type: from_csv
    file: include/series_backwards.csv
    column: height
    interpolation: hold
  sc: {type: scope}
connections:
  - {from: road, to: sc}
