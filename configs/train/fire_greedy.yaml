# A fire agent (the paper's adversary: PPO on eq. 10) trained against fixed robots, here the scripted
# `greedy` (the paper's Greedy). Run: firescape train-fire configs/train/fire_greedy.yaml --run-id fire_greedy
# (--against planner, or a robot policy such as arlr-o or arlr-o-clone, trains against those). Values are those of the
# ARLR configs' fire section unless marked (ours).
against: greedy
env:
  fire: adversary
  reward: optimized         # the robots' reward; the fire agent's is eq. 10 either way
  building: null            # the shipped default building
  training: true            # invalid fire placements are penalised (-200) and make no fire
fire:                       # PPO
  batch_size: 128           # (ours: decisions are few, 8 per episode) ARLR configs: 1024
  buffer_size: 512          # (ours: 64 episodes per update) ARLR configs: 10240
  learning_rate: 3.0e-4
  learning_rate_schedule: linear
  learning_rate_floor: 0.1  # (ours)
  value_clipping: false     # (ours)
  reward_normalization: true  # (ours)
  beta: 0.005
  epsilon: 0.2
  lambd: 0.95
  num_epoch: 3
  gamma: 0.99
  time_horizon: 64
  strength: 0.01            # (ours)
  network:
    hidden_units: 256
    num_layers: 3
    normalize: false
    memory_size: 0          # the fire agent sees the whole state when it acts
num_envs: 8                 # (ours)
workers: 0                  # (ours) the envs step in the trainer's process
max_steps: 20000            # (ours) env steps summed over envs: against scripted robots, fire decisions
stop: max_steps             # (ours) or flat: end at the first summary whose reward curve is flat (--until-flat)
checkpoint_interval: 4096   # (ours) and after the first update
keep_checkpoints: 3
summary_freq: 1024          # (ours)
seed: 0
torch_threads: 1
