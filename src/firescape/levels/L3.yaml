# Level L3 for the default building (floors 1-based, x/y in metres).
firescape_level: 1
name: L3
building: default
description: "Seven sources, four on floor 1, faster spread."
spread_rate_per_s: 0.06
spread_seed: 404
sources:
  - {time_s: 0, floor: 1, x: 13.5, y: 39.5}
  - {time_s: 10, floor: 2, x: 53.5, y: 16.5}
  - {time_s: 20, floor: 1, x: 25.5, y: 27.5}
  - {time_s: 30, floor: 3, x: 51.5, y: 21.5}
  - {time_s: 40, floor: 2, x: 50.5, y: 33.5}
  - {time_s: 50, floor: 1, x: 15.5, y: 17.5}
  - {time_s: 60, floor: 1, x: 6.5, y: 32.5}
