# Level L4 for the default building (floors 1-based, x/y in metres).
firescape_level: 1
name: L4
building: default
description: "Seven sources, four on floor 1, two of them early in its corridors; sources every 5 s, L5's spread rate."
spread_rate_per_s: 0.065
spread_seed: 303
sources:
  - {time_s: 0, floor: 2, x: 57.5, y: 20.5}
  - {time_s: 5, floor: 1, x: 29.5, y: 13.5}
  - {time_s: 10, floor: 2, x: 56.5, y: 36.5}
  - {time_s: 15, floor: 1, x: 1.5, y: 21.5}
  - {time_s: 20, floor: 1, x: 44.5, y: 23.5}
  - {time_s: 25, floor: 3, x: 9.5, y: 35.5}
  - {time_s: 30, floor: 1, x: 25.5, y: 27.5}
