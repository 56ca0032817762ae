# The shipped rlr-o-clone policy's training (firescape/data/policies/rlr-o-clone/; rlr-o up to 0.2.0): configs/train/rlr_optimized.yaml with
# behavioural cloning from the planner's robots and a run length that fits this 2-core machine. First:
#   firescape record-demos --episodes 600 --config configs/train/shipped/rlr_optimized.yaml --out results/demos/greedy_plan_600.npz
# then: firescape train configs/train/shipped/rlr_optimized.yaml --run-id rlr-o-clone   (Ctrl-C and --resume are fine), then firescape ship-policy results/rlr-o-clone --name rlr-o-clone
# RLR-O (paper §V-A): robots trained with MA-POCA, random fire sources (no adversary), reward "optimized".
# Values from the paper's Table II unless marked (ours).
env:
  fire: random
  reward: optimized
  robot_command: learned
  building: null            # the shipped default building
  training: true            # invalid fire placements are penalised
  navigation_credit: once_toward_exit  # (ours) "paper" pays every hand-off, repeatable, upstairs too
  route_features: greedy_plan  # (ours) door deadlines, then what the planner's robots would do now (firescape.env.route_features)
robots:                     # MA-POCA
  behavioral_cloning:       # (ours) ML-Agents' BC from demonstrations of the planner's robots
    demo_path: results/demos/greedy_plan_600.npz
    strength: 0.5
    steps: 100000            # the BC loss fades linearly to 0 over these env steps
    samples_per_update: 0    # the whole file at every update
    batch_size: 512
    warm_start_epochs: 20    # pure cloning before the first rollout (the study: a clone near the planner)
  batch_size: 512           # (ours, measured: docs/learning.md) Table II: 1024
  buffer_size: 5120         # (ours, measured: docs/learning.md) Table II: 20480
  learning_rate: 3.0e-4     # (ours: ML-Agents' default) Table II: 1e-4
  learning_rate_schedule: linear
  learning_rate_floor: 0.1  # (ours) the linear schedule ends at 10% of learning_rate
  value_clipping: false     # (ours) ML-Agents clips value and baseline losses to epsilon
  reward_normalization: true  # (ours) rewards / running std of the discounted return
  beta: 0.005
  epsilon: 0.2
  lambd: 0.95
  num_epoch: 3
  gamma: 0.90
  time_horizon: 64
  strength: 0.01            # (ours) reward scale seen by the learner
  network:
    hidden_units: 256
    num_layers: 3
    normalize: true
    memory_size: 128        # LSTM ("forget gate"); size (ours)
    sequence_length: 16     # (ours)
fire:                       # PPO (used with env.fire: adversary)
  batch_size: 1024
  buffer_size: 10240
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
    memory_size: 0          # (ours) the fire agent sees the whole state when it acts
adversarial:
  solver_updates_per_generator_update: 4   # (ours)
num_envs: 16                # (ours)
workers: 1                  # (ours) four runs share the machine's two cores
max_steps: 100000           # (ours) the budget of one run on this machine (about 70 min with two at once); BC has faded out by then
checkpoint_interval: 50000  # (ours) and after the first update
keep_checkpoints: 5         # (ours)
summary_freq: 5000          # (ours)
seed: 0
torch_threads: 1            # (ours) while collecting
update_threads: 1           # (ours) during updates; 2 uses the idle workers' core on a quiet machine, and is far slower on a busy one
