# expect: 5:48: block 'bump' (road_bump): speed must be positive (m/s), not -5.55556
parameters:
  V: -20
blocks:
  bump: {type: road_bump, height: 0.05, speed: V/3.6}
  sc: {type: scope}
connections:
  - {from: bump.height, to: sc}
