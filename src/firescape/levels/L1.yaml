# Level L1 for the default building (floors 1-based, x/y in metres).
firescape_level: 1
name: L1
building: default
description: "Easiest: four sources on the upper floors, slow spread."
spread_rate_per_s: 0.02
spread_seed: 101
sources:
  - {time_s: 0, floor: 3, x: 1.5, y: 17.5}
  - {time_s: 10, floor: 3, x: 2.5, y: 40.5}
  - {time_s: 20, floor: 2, x: 14.5, y: 31.5}
  - {time_s: 30, floor: 2, x: 14.5, y: 19.5}
