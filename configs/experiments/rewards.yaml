# Reward-function comparison (paper §V-A, Fig. 4): RLR-B, RLR-O, ARLR-B, ARLR-O, several MA-POCA
# training runs each (the paper: 5), mean group cumulative reward with standard-error bands.
# Flags of `firescape experiment rewards` override these values (--methods picks some of them).
experiment: rewards
# method name: its training config (a relative path: from the working directory, else the checkout)
methods:
  RLR-B: configs/train/rlr_basic.yaml
  RLR-O: configs/train/rlr_optimized.yaml
  ARLR-B: configs/train/arlr_basic.yaml
  ARLR-O: configs/train/arlr_optimized.yaml
runs: 5                  # training runs per method, seeds seed .. seed + runs - 1
seed: 0
max_steps: null          # training steps per run; null: each training config's own
num_envs: null           # parallel environments per run; null: each training config's own
summary_freq: null       # steps between logged curve points; null: each training config's own
