experiment: robustness
strategies:
- none
- greedy
- planner
- rlr
- arlr
- rlr-b
- arlr-b
- rlr-o-clone
- arlr-o-clone
- lookahead-oracle
sources:
- random
- L5
- L5:drawn
- fire-agent:vs-greedy
- fire-agent:vs-planner
- fire-agent:vs-rlr
- fire-agent:vs-rlr-b
- fire-agent:arlr-o-adversary
- fire-agent:arlr-b-adversary
- gwc
baseline: random
episodes: 100
seed: 0
gwc_episodes: 20
strategy_episodes:
  lookahead-oracle: 20
compare:
- - arlr
  - rlr
- - arlr-b
  - rlr-b
- - arlr-o-clone
  - rlr-o-clone
workers: 2
building: null
population: null
reward: optimized
bootstrap_samples: 10000
bootstrap_seed: 0
