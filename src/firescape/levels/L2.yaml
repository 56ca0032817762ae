# Level L2 for the default building (floors 1-based, x/y in metres).
firescape_level: 1
name: L2
building: default
description: "Five sources, three on floor 1."
spread_rate_per_s: 0.055
spread_seed: 202
sources:
  - {time_s: 0, floor: 3, x: 36.5, y: 12.5}
  - {time_s: 10, floor: 2, x: 48.5, y: 18.5}
  - {time_s: 20, floor: 1, x: 20.5, y: 21.5}
  - {time_s: 30, floor: 1, x: 48.5, y: 22.5}
  - {time_s: 40, floor: 1, x: 40.5, y: 15.5}
