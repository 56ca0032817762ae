# Level L5 for the default building (floors 1-based, x/y in metres).
firescape_level: 1
name: L5
building: default
description: "Hardest: eight sources, four on floor 1 (the one at 30 s in the central spine), fastest spread."
spread_rate_per_s: 0.065
spread_seed: 505
sources:
  - {time_s: 0, floor: 2, x: 56.5, y: 34.5}
  - {time_s: 10, floor: 1, x: 57.5, y: 36.5}
  - {time_s: 20, floor: 3, x: 50.5, y: 16.5}
  - {time_s: 30, floor: 1, x: 29.5, y: 29.5}
  - {time_s: 40, floor: 2, x: 43.5, y: 32.5}
  - {time_s: 50, floor: 1, x: 27.5, y: 6.5}
  - {time_s: 60, floor: 2, x: 39.5, y: 17.5}
  - {time_s: 70, floor: 1, x: 54.5, y: 42.5}  # the nearest cell the fire has not reached by 70 s
