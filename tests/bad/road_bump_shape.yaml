# expect: 3:44: block 'bump' (road_bump): shape must be half_sine or cosine, not 'square'
blocks:
  bump: {type: road_bump, speed: 5, shape: square}
  sc: {type: scope}
connections:
  - {from: bump.height, to: sc}
# schema: invalid
