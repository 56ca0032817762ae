experiment: robustness
strategies:
- none
- greedy
- planner
- rlr
- arlr
sources:
- random
- L3:drawn
- fire-agent:vs-greedy-short
- gwc
baseline: random
episodes: 100
seed: 0
gwc_episodes: 20
compare:
- - arlr
  - rlr
workers: 1
building: null
population: null
reward: optimized
bootstrap_samples: 10000
bootstrap_seed: 0
