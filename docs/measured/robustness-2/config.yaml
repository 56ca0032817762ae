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
- rlr-b-clone
- arlr-b-clone
- lookahead-oracle
sources:
- random
- L5
- L5:drawn
- fire-agent:vs-greedy
- fire-agent:vs-planner
- fire-agent:vs-rlr
- fire-agent:vs-arlr
- fire-agent:vs-rlr-b
- fire-agent:vs-rlr-o-clone
- fire-agent:vs-arlr-o-clone
- fire-agent:vs-rlr-b-clone
- fire-agent:vs-arlr-b-clone
- fire-agent:arlr-o-adversary
- fire-agent:arlr-b-adversary
- gwc
baseline: random
episodes: 200
seed: 0
gwc_episodes: 40
strategy_episodes:
  lookahead-oracle: 20
compare:
- - arlr
  - rlr
- - arlr-b
  - rlr-b
- - arlr-o-clone
  - rlr-o-clone
- - arlr-b-clone
  - rlr-b-clone
workers: 1
building: null
population: null
reward: optimized
constants: docs/measured/exp1_constants.yaml
bootstrap_samples: 10000
bootstrap_seed: 0
