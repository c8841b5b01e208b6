# A road profile measured in metres along the road, driven at 5 m/s
# (test_sources_csv_distance): the samples come at x / 5 seconds.
simulation:
  stop: 3
  output_interval: 0.1
blocks:
  road: {type: from_csv, file: sources_road.csv, column: height, distance_column: x, speed: 5}
  sc: {type: scope}
connections:
  - {from: road, to: sc}
