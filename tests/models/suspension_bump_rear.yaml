# models/suspension_bump.yaml with the rear wheel's road made a second
# way (test_suspension_bump): a road_bump of its own, the same bump
# d + l1 + l2 ahead of the rear wheel, instead of the front road through
# two transport delays.
#   blocksim run models/suspension_bump.yaml --with tests/models/suspension_bump_rear.yaml
swap: "the rear wheel's road a road_bump of its own, d + l1 + l2 ahead"
remove: [y2, y2dot]
blocks:
  rear_road: {type: road_bump, height: h, length: L, speed: v, distance: d + l1 + l2}
connections:
  - {from: rear_road.height, to: [rear_stretch.1, road.2]}
  - {from: rear_road.rate, to: rear_stretch_rate.1}
