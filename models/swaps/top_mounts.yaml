# Figure 11's dampers on rubber top mounts: each damper c in series with
# a mount of stiffness kb, so its force follows the stretch rate with a
# lag c/kb (a Maxwell element):  F = c/(c/kb s + 1) (y' - x' +- l θ').
#   blocksim run models/suspension.yaml --with models/swaps/top_mounts.yaml
# (A damper with different compression and rebound coefficients is
# models/swaps/asymmetric_damper.yaml, an fcn on the stretch rate.)
swap: "Figure 11's damper gains as dampers on top mounts (c in series with kb)"
parameters:
  kb: 2e5                     # mount stiffness (N/m)
replace:
  fig11_c1: {type: transfer_function, num: [c1], den: [c1/kb, 1]}
  fig11_c2: {type: transfer_function, num: [c2], den: [c2/kb, 1]}
