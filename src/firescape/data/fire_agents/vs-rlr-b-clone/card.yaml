format: firescape-fire-agent-card v1
name: vs-rlr-b-clone
note: 'PPO on eq. 10 against the rlr-b-clone robots (RLR-B''s robots cloned from the
  planner, the shipped clone) on the world after 0.2.0: 71,680 robot env steps, 8,726
  fire decisions, trained with --until-flat (max 700,000) and stopped at the first
  summary where the card''s plateau test called its reward curve flat (change +1,
  95 % -289 to +290, bound 307). Trained on in a copy to 144,000 env steps, the reward''s
  level barely moved (the change over the last fifth stayed within -170 to +200 of
  a rise of about 3,100) and the test called it flat at 45 of the next 71 summaries,
  at 32 of the 34 after 110,000. Trained against rlr-b-clone for the cross-play test
  of ARLR-B-clone against RLR-B-clone.'
trained_against: rlr-b-clone
fire_agent:
  file: fire_agent.pt
  sha256: 73dd4dd02dac40309fe7e38dc7aaf6c1e59f53f60b32f89adaf81d1bea0afca9
  step: 71680
  decisions: 8726
  source: fa-rlr-b-clone-s0/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-rlr-b-clone-s0
  seed: 0
  env_steps: 71680
  decisions: 8726
  updates: 17
  wall_time_s: 268.5
  config:
    against: rlr-b-clone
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
        stair_flight_capacity: 20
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
    max_steps: 700000
    stop: flat
    checkpoint_interval: 4096
    keep_checkpoints: 3
    summary_freq: 1024
    seed: 0
    torch_threads: 1
reward_curve:
- step: 1024
  fire_reward: -1312.58
  survival_pct: 75.0
  global_health: 46.24
- step: 2048
  fire_reward: -1631.75
  survival_pct: 72.31
  global_health: 44.33
- step: 3072
  fire_reward: -536.95
  survival_pct: 78.97
  global_health: 48.0
- step: 4096
  fire_reward: 285.31
  survival_pct: 85.9
  global_health: 52.1
- step: 5120
  fire_reward: 902.34
  survival_pct: 88.33
  global_health: 52.15
- step: 6144
  fire_reward: 758.78
  survival_pct: 88.75
  global_health: 53.99
- step: 7168
  fire_reward: 787.67
  survival_pct: 88.67
  global_health: 54.73
- step: 8192
  fire_reward: -119.62
  survival_pct: 82.58
  global_health: 49.9
- step: 9216
  fire_reward: -140.26
  survival_pct: 82.4
  global_health: 49.72
- step: 10240
  fire_reward: -254.26
  survival_pct: 81.46
  global_health: 49.97
- step: 11264
  fire_reward: 178.58
  survival_pct: 84.31
  global_health: 51.39
- step: 12288
  fire_reward: 392.23
  survival_pct: 84.76
  global_health: 50.98
- step: 13312
  fire_reward: -75.91
  survival_pct: 82.92
  global_health: 50.83
- step: 14336
  fire_reward: 1177.38
  survival_pct: 90.61
  global_health: 53.44
- step: 15360
  fire_reward: 719.08
  survival_pct: 87.56
  global_health: 52.92
- step: 16384
  fire_reward: 758.56
  survival_pct: 87.65
  global_health: 52.84
- step: 17408
  fire_reward: 94.4
  survival_pct: 84.74
  global_health: 52.0
- step: 18432
  fire_reward: 617.09
  survival_pct: 87.33
  global_health: 53.47
- step: 19456
  fire_reward: 453.93
  survival_pct: 86.46
  global_health: 51.46
- step: 20480
  fire_reward: 1541.12
  survival_pct: 92.5
  global_health: 54.27
- step: 21504
  fire_reward: 482.12
  survival_pct: 85.26
  global_health: 51.54
- step: 22528
  fire_reward: 1017.91
  survival_pct: 89.67
  global_health: 53.78
- step: 23552
  fire_reward: 1538.73
  survival_pct: 91.92
  global_health: 53.84
- step: 24576
  fire_reward: 941.48
  survival_pct: 89.17
  global_health: 53.69
- step: 25600
  fire_reward: 1480.65
  survival_pct: 92.65
  global_health: 55.51
- step: 26624
  fire_reward: 1184.25
  survival_pct: 90.52
  global_health: 54.37
- step: 27648
  fire_reward: 1094.33
  survival_pct: 89.33
  global_health: 52.73
- step: 28672
  fire_reward: 1586.14
  survival_pct: 92.05
  global_health: 53.44
- step: 29696
  fire_reward: 1591.78
  survival_pct: 93.12
  global_health: 55.31
- step: 30720
  fire_reward: 1522.45
  survival_pct: 92.08
  global_health: 55.01
- step: 31744
  fire_reward: 1912.8
  survival_pct: 95.14
  global_health: 55.89
- step: 32768
  fire_reward: 1646.97
  survival_pct: 93.11
  global_health: 54.13
- step: 33792
  fire_reward: 1522.24
  survival_pct: 92.78
  global_health: 54.65
- step: 34816
  fire_reward: 779.85
  survival_pct: 87.75
  global_health: 52.81
- step: 35840
  fire_reward: 1473.41
  survival_pct: 92.5
  global_health: 54.75
- step: 36864
  fire_reward: 1499.56
  survival_pct: 92.05
  global_health: 54.12
- step: 37888
  fire_reward: 791.34
  survival_pct: 88.06
  global_health: 51.98
- step: 38912
  fire_reward: 1433.0
  survival_pct: 91.67
  global_health: 53.37
- step: 39936
  fire_reward: 1518.41
  survival_pct: 92.22
  global_health: 55.19
- step: 40960
  fire_reward: 1759.12
  survival_pct: 93.67
  global_health: 54.33
- step: 41984
  fire_reward: 1737.08
  survival_pct: 94.02
  global_health: 55.57
- step: 43008
  fire_reward: 1773.39
  survival_pct: 93.78
  global_health: 54.75
- step: 44032
  fire_reward: 932.69
  survival_pct: 88.64
  global_health: 52.05
- step: 45056
  fire_reward: 1671.99
  survival_pct: 93.44
  global_health: 54.69
- step: 46080
  fire_reward: 1428.34
  survival_pct: 91.57
  global_health: 54.69
- step: 47104
  fire_reward: 1640.48
  survival_pct: 93.22
  global_health: 54.82
- step: 48128
  fire_reward: 1241.21
  survival_pct: 91.11
  global_health: 54.9
- step: 49152
  fire_reward: 1575.18
  survival_pct: 93.54
  global_health: 56.17
- step: 50176
  fire_reward: 1722.15
  survival_pct: 94.38
  global_health: 55.1
- step: 51200
  fire_reward: 1452.4
  survival_pct: 92.31
  global_health: 54.57
- step: 52224
  fire_reward: 1538.03
  survival_pct: 93.19
  global_health: 55.07
- step: 53248
  fire_reward: 1156.01
  survival_pct: 89.86
  global_health: 54.23
- step: 54272
  fire_reward: 1989.65
  survival_pct: 95.69
  global_health: 56.84
- step: 55296
  fire_reward: 1753.9
  survival_pct: 94.22
  global_health: 55.9
- step: 56320
  fire_reward: 1892.35
  survival_pct: 94.11
  global_health: 55.13
- step: 57344
  fire_reward: 2021.42
  survival_pct: 96.03
  global_health: 56.41
- step: 58368
  fire_reward: 1657.79
  survival_pct: 93.33
  global_health: 54.59
- step: 59392
  fire_reward: 1483.93
  survival_pct: 91.96
  global_health: 54.13
- step: 60416
  fire_reward: 1729.06
  survival_pct: 93.61
  global_health: 55.82
- step: 61440
  fire_reward: 1694.94
  survival_pct: 92.86
  global_health: 54.04
- step: 62464
  fire_reward: 1715.64
  survival_pct: 94.06
  global_health: 55.95
- step: 63488
  fire_reward: 2035.12
  survival_pct: 95.12
  global_health: 55.93
- step: 64512
  fire_reward: 1789.72
  survival_pct: 93.89
  global_health: 54.83
- step: 65536
  fire_reward: 1674.2
  survival_pct: 93.0
  global_health: 55.18
- step: 66560
  fire_reward: 1871.5
  survival_pct: 94.23
  global_health: 54.21
- step: 67584
  fire_reward: 1812.4
  survival_pct: 93.89
  global_health: 55.32
- step: 68608
  fire_reward: 1655.2
  survival_pct: 93.22
  global_health: 55.15
- step: 69632
  fire_reward: 1652.28
  survival_pct: 93.23
  global_health: 55.31
- step: 70656
  fire_reward: 1952.47
  survival_pct: 94.56
  global_health: 53.95
- step: 71680
  fire_reward: 1649.24
  survival_pct: 93.1
  global_health: 55.65
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 57344
  window_end_step: 71680
  summaries: 15
  change: 0.615
  change_ci95:
  - -288.745
  - 289.976
  rise: 3072.241
commit: 9662121fe1c8c966dc6cc369e0a44bd0c411b3a8
evaluated_at_commit: 9327bd0914414eb8199dd0880ba0791e4a51642c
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
  - rlr-b-clone
  fires:
  - fire-agent:vs-rlr-b-clone
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-rlr-b-clone
    n: 20
    survival_pct: 88.0
    survival_pct_sem: 1.643
    global_health: 51.158
    global_health_sem: 0.949
    fire_deaths: 2.05
    smoke_deaths: 5.15
    difficulty: 2505.666
  - strategy: none
    fire: random
    n: 20
    survival_pct: 76.5
    survival_pct_sem: 4.341
    global_health: 45.603
    global_health_sem: 2.291
    fire_deaths: 7.5
    smoke_deaths: 6.6
    difficulty: 4525.987
  - strategy: greedy
    fire: fire-agent:vs-rlr-b-clone
    n: 20
    survival_pct: 92.5
    survival_pct_sem: 1.541
    global_health: 54.88
    global_health_sem: 1.009
    fire_deaths: 1.0
    smoke_deaths: 3.5
    difficulty: 2410.719
  - strategy: greedy
    fire: random
    n: 20
    survival_pct: 79.333
    survival_pct_sem: 4.067
    global_health: 48.768
    global_health_sem: 2.371
    fire_deaths: 6.7
    smoke_deaths: 5.7
    difficulty: 4545.23
  - strategy: planner
    fire: fire-agent:vs-rlr-b-clone
    n: 20
    survival_pct: 93.083
    survival_pct_sem: 1.492
    global_health: 55.566
    global_health_sem: 0.97
    fire_deaths: 1.05
    smoke_deaths: 3.1
    difficulty: 2393.495
  - strategy: planner
    fire: random
    n: 20
    survival_pct: 80.667
    survival_pct_sem: 4.36
    global_health: 49.507
    global_health_sem: 2.537
    fire_deaths: 6.25
    smoke_deaths: 5.35
    difficulty: 4497.83
  - strategy: rlr-b-clone
    fire: fire-agent:vs-rlr-b-clone
    n: 20
    survival_pct: 91.167
    survival_pct_sem: 1.715
    global_health: 54.233
    global_health_sem: 1.011
    fire_deaths: 2.2
    smoke_deaths: 3.1
    difficulty: 2364.043
  - strategy: rlr-b-clone
    fire: random
    n: 20
    survival_pct: 80.417
    survival_pct_sem: 4.369
    global_health: 48.656
    global_health_sem: 2.359
    fire_deaths: 7.7
    smoke_deaths: 4.05
    difficulty: 4369.321
shipped_at: '2026-12-24T14:35:14+00:00'
