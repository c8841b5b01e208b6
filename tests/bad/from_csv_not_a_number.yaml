# expect: 5:11: block 'road' (from_csv): 'include/series_text.csv' row 4: 'n/a' in column 'height' is not a number
blocks:
  road:
    type: from_csv
    file: include/series_text.csv
    column: height
  sc: {type: scope}
connections:
  - {from: road, to: sc}
