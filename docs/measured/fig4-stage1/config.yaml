experiment: rewards
methods:
  RLR-B: configs/train/rlr_basic.yaml
  RLR-O: configs/train/rlr_optimized.yaml
  ARLR-B: configs/train/arlr_basic.yaml
  ARLR-O: configs/train/arlr_optimized.yaml
runs: 1
seed: 0
max_steps: 2000000
num_envs: null
summary_freq: null
