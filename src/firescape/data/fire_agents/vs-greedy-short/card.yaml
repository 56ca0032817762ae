format: firescape-fire-agent-card v1
name: vs-greedy-short
note: 'A short demonstration run, not a finished adversary: 22,000 fire decisions
  (2,750 episodes, 43 PPO updates, 16 minutes of one core on a busy 2-core machine)
  against the scripted greedy. Its eq. 10 reward rose from -3 to about 1,700 per episode
  within 8,000 decisions and moved little after, but it was not trained until flat
  over the last fifth of a longer run, nor checked against other strategies. Trained
  with env.training true (an invalid placement makes no fire and costs -200); played,
  as every fire mode outside training, with invalid placements moved to a random valid
  cell.'
trained_against: greedy
fire_agent:
  file: fire_agent.pt
  sha256: 4e0654e67f696a72d34a65f20ffee6444a944af83d404c72fa92a3203e1cfc36
  step: 22000
  decisions: 22000
  source: vs-greedy-short/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: vs-greedy-short
  seed: 0
  env_steps: 22000
  decisions: 22000
  updates: 43
  wall_time_s: 971.2
  config:
    against: greedy
    env:
      building: null
      fire: adversary
      level: L3
      reward: optimized
      robot_command: learned
      training: true
      population: null
      max_decision_interval_s: 10.0
      grid_size: 40
      max_cycles: null
      navigation_credit: once_toward_exit
      route_features: none
      rewards:
        evacuated_bonus: null
        death_penalty: null
        navigation_group: null
        rate_per_frame: 0.01
        encounter_fire: -100.0
        destroyed: null
        navigation_individual: null
        fire_invalid: -200.0
        fire_death: -200.0
        fire_low_health_slope: 5.0
        fire_high_health_slope: 1.25
        fire_peak_health: 20.0
      sim:
        dt_s: 0.1
        max_duration_s: 300.0
        initial_health: 100.0
        smoke_damage_per_s: 0.5
        heat_damage_per_s: 20.0
        heat_radius_m: 1.5
        walk_speed_mean_mps: 1.34
        walk_speed_std_mps: 0.26
        walk_speed_min_mps: 0.6
        walk_speed_max_mps: 2.0
        body_radius_m: 0.25
        time_gap_s: 1.0
        neighbour_repulsion: 8.0
        neighbour_repulsion_range_m: 0.1
        wall_repulsion: 5.0
        wall_repulsion_range_m: 0.02
        spawn_tries: 200
        fov_deg: 120.0
        n_rays: 15
        view_range_m: 20.0
        sign_range_m: 40.0
        sign_reach_cells: 2
        memory_size: 20
        look_round_looks: 3
        side_glances: true
        follow_radius_m: 10.0
        follow_distance_m: 1.5
        leader_grace_s: 3.0
        think_interval_s: 0.3
        door_preference: 0.05
        room_door_preference: 0.9
        stuck_time_s: 4.0
        flame_avoid_radius_m: 1.5
        spawn_fire_clearance_m: 2.0
        stair_flight_length_m: 7.0
        stair_down_speed_factor: 0.518
        stair_up_speed_factor: 0.455
        stair_flow_per_s: 1.2
        trust_probability: 1.0
        team_release_m: 6.0
        door_path_max_ratio: 2.0
        robot_speed_mps: 1.2
        snap_radius_m: 5.0
        robot_fire_radius_m: 1.0
        robot_reach_m: 0.3
        robot_fire_clearance_cells: 1
        spread_rate_per_s: 0.05
        fire_sources: 8
        first_fire_s: 0.0
        fire_interval_s: 10.0
    fire:
      batch_size: 128
      buffer_size: 512
      learning_rate: 0.0003
      learning_rate_schedule: linear
      learning_rate_floor: 0.1
      beta: 0.005
      beta_schedule: linear
      epsilon: 0.2
      epsilon_schedule: linear
      lambd: 0.95
      num_epoch: 3
      gamma: 0.99
      strength: 0.01
      time_horizon: 64
      max_grad_norm: 0.5
      value_clipping: false
      reward_normalization: true
      network:
        hidden_units: 256
        num_layers: 3
        normalize: false
        memory_size: 0
        sequence_length: 16
    num_envs: 8
    workers: 0
    max_steps: 22000
    checkpoint_interval: 4096
    keep_checkpoints: 3
    summary_freq: 1024
    seed: 0
    torch_threads: 1
reward_curve:
- step: 1024
  fire_reward: -2.88
  survival_pct: 83.32
  global_health: 50.66
- step: 2048
  fire_reward: 200.22
  survival_pct: 84.35
  global_health: 51.52
- step: 3072
  fire_reward: 361.18
  survival_pct: 85.25
  global_health: 51.21
- step: 4096
  fire_reward: 1100.76
  survival_pct: 90.3
  global_health: 53.77
- step: 5120
  fire_reward: 1000.13
  survival_pct: 89.57
  global_health: 53.47
- step: 6144
  fire_reward: 1435.58
  survival_pct: 92.08
  global_health: 54.24
- step: 7168
  fire_reward: 1430.62
  survival_pct: 92.33
  global_health: 54.65
- step: 8192
  fire_reward: 1676.74
  survival_pct: 93.4
  global_health: 54.75
- step: 9216
  fire_reward: 1555.66
  survival_pct: 93.06
  global_health: 54.87
- step: 10240
  fire_reward: 1524.71
  survival_pct: 92.96
  global_health: 55.11
- step: 11264
  fire_reward: 1479.13
  survival_pct: 92.58
  global_health: 54.31
- step: 12288
  fire_reward: 1616.35
  survival_pct: 93.41
  global_health: 55.07
- step: 13312
  fire_reward: 1700.8
  survival_pct: 93.67
  global_health: 55.53
- step: 14336
  fire_reward: 1721.58
  survival_pct: 93.92
  global_health: 55.02
- step: 15360
  fire_reward: 1671.26
  survival_pct: 93.5
  global_health: 55.02
- step: 16384
  fire_reward: 1674.05
  survival_pct: 93.76
  global_health: 54.97
- step: 17408
  fire_reward: 1708.47
  survival_pct: 93.65
  global_health: 54.81
- step: 18432
  fire_reward: 1664.99
  survival_pct: 93.45
  global_health: 54.73
- step: 19456
  fire_reward: 1677.64
  survival_pct: 93.89
  global_health: 55.53
- step: 20480
  fire_reward: 1720.43
  survival_pct: 93.72
  global_health: 54.46
- step: 21504
  fire_reward: 1733.49
  survival_pct: 93.95
  global_health: 55.28
- step: 22000
  fire_reward: 1841.47
  survival_pct: 94.88
  global_health: 55.11
commit: 1387d9acee56bcd4c3d86db82707f130e9af22e5
evaluated_at_commit: 251d2ebcc0d9b4c392ac457ef82e73ea67c3b57d
machine:
  cpu_cores: 2
  platform: Linux-6.18.44-fc-v5701-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  hosts:
  - vm
evaluation:
  episodes: 20
  seed: 1000000
  strategies:
  - none
  - greedy
  - planner
  fires:
  - fire-agent:vs-greedy-short
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-greedy-short
    n: 20
    survival_pct: 90.0
    survival_pct_sem: 1.481
    global_health: 51.3
    global_health_sem: 0.844
    fire_deaths: 0.75
    smoke_deaths: 5.25
    difficulty: 2058.841
  - strategy: none
    fire: random
    n: 20
    survival_pct: 76.083
    survival_pct_sem: 4.476
    global_health: 45.389
    global_health_sem: 2.339
    fire_deaths: 7.85
    smoke_deaths: 6.5
    difficulty: 4519.758
  - strategy: greedy
    fire: fire-agent:vs-greedy-short
    n: 20
    survival_pct: 92.25
    survival_pct_sem: 1.437
    global_health: 54.391
    global_health_sem: 1.01
    fire_deaths: 1.25
    smoke_deaths: 3.4
    difficulty: 2068.725
  - strategy: greedy
    fire: random
    n: 20
    survival_pct: 78.667
    survival_pct_sem: 4.042
    global_health: 47.654
    global_health_sem: 2.273
    fire_deaths: 7.05
    smoke_deaths: 5.75
    difficulty: 4497.219
  - strategy: planner
    fire: fire-agent:vs-greedy-short
    n: 20
    survival_pct: 92.583
    survival_pct_sem: 1.541
    global_health: 54.762
    global_health_sem: 0.999
    fire_deaths: 1.15
    smoke_deaths: 3.3
    difficulty: 2053.41
  - strategy: planner
    fire: random
    n: 20
    survival_pct: 80.917
    survival_pct_sem: 4.214
    global_health: 48.539
    global_health_sem: 2.414
    fire_deaths: 6.55
    smoke_deaths: 4.9
    difficulty: 4476.151
shipped_at: '2026-12-23T23:13:52+00:00'
