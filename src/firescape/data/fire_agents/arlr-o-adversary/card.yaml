format: firescape-fire-agent-card v1
name: arlr-o-adversary
note: 'ARLR-O''s own adversary: the PPO fire agent (eq. 10) co-trained with the from-scratch
  arlr-o robots for 501,472 env steps on the 0.2.0 world (stage 1 of issue 27). Co-trained,
  so its reward curve follows the robots'' learning and is not flat (see the plateau
  line).'
trained_against: co-trained
fire_agent:
  file: fire_agent.pt
  sha256: 77013e9a2c385bebe5af08d575d571410f0ada2cfe8e3fa403065485101cf1b9
  step: 501472
  decisions: -1
  source: arlr-o-scratch-s0/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: arlr-o-scratch-s0
  seed: 0
  env_steps: 501472
  decisions: -1
  updates: 61
  wall_time_s: 2596.0
  config:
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
      robot_driver: null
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
    robots:
      batch_size: 512
      buffer_size: 5120
      learning_rate: 0.0003
      learning_rate_schedule: linear
      learning_rate_floor: 0.1
      beta: 0.005
      beta_schedule: linear
      epsilon: 0.2
      epsilon_schedule: linear
      lambd: 0.95
      num_epoch: 3
      gamma: 0.9
      strength: 0.01
      time_horizon: 64
      max_grad_norm: 0.5
      value_clipping: false
      reward_normalization: true
      network:
        hidden_units: 256
        num_layers: 3
        normalize: true
        memory_size: 128
        sequence_length: 16
    fire:
      batch_size: 1024
      buffer_size: 10240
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
    adversarial:
      solver_updates_per_generator_update: 4
    num_envs: 16
    workers: 2
    workers_backend: process
    ray_address: null
    max_steps: 2000000
    checkpoint_interval: 50000
    keep_checkpoints: 5
    summary_freq: 5000
    seed: 0
    torch_threads: 1
    update_threads: 1
    collection: sync
reward_curve:
- step: 5120
  fire_reward: -5353.44
  survival_pct: 47.62
  global_health: 28.8
- step: 10240
  fire_reward: -5304.8
  survival_pct: 47.82
  global_health: 29.58
- step: 15360
  fire_reward: -5030.95
  survival_pct: 49.42
  global_health: 29.76
- step: 20480
  fire_reward: -5109.42
  survival_pct: 49.21
  global_health: 29.52
- step: 25600
  fire_reward: -3940.37
  survival_pct: 56.35
  global_health: 33.07
- step: 30720
  fire_reward: -4786.09
  survival_pct: 51.28
  global_health: 31.57
- step: 35840
  fire_reward: -3822.23
  survival_pct: 57.15
  global_health: 33.77
- step: 40960
  fire_reward: -3927.48
  survival_pct: 56.87
  global_health: 33.81
- step: 45056
  fire_reward: -3640.83
  survival_pct: 58.85
  global_health: 35.16
- step: 50176
  fire_reward: -3548.42
  survival_pct: 59.09
  global_health: 35.36
- step: 55296
  fire_reward: -3712.62
  survival_pct: 58.62
  global_health: 34.48
- step: 60416
  fire_reward: -3435.59
  survival_pct: 60.27
  global_health: 36.28
- step: 65536
  fire_reward: -3269.51
  survival_pct: 61.26
  global_health: 36.48
- step: 70656
  fire_reward: -3485.78
  survival_pct: 59.92
  global_health: 36.17
- step: 75776
  fire_reward: -2683.94
  survival_pct: 65.3
  global_health: 39.64
- step: 80896
  fire_reward: -2583.41
  survival_pct: 65.84
  global_health: 39.13
- step: 86016
  fire_reward: -2766.06
  survival_pct: 64.76
  global_health: 39.0
- step: 90112
  fire_reward: -2772.98
  survival_pct: 64.53
  global_health: 38.83
- step: 95232
  fire_reward: -2745.65
  survival_pct: 64.64
  global_health: 38.99
- step: 100352
  fire_reward: -2823.71
  survival_pct: 64.26
  global_health: 38.59
- step: 105472
  fire_reward: -2216.43
  survival_pct: 67.85
  global_health: 40.34
- step: 110592
  fire_reward: -1940.66
  survival_pct: 69.88
  global_health: 40.96
- step: 115712
  fire_reward: -1801.23
  survival_pct: 71.24
  global_health: 42.93
- step: 120832
  fire_reward: -2023.96
  survival_pct: 69.49
  global_health: 40.76
- step: 125952
  fire_reward: -1774.59
  survival_pct: 71.18
  global_health: 42.17
- step: 130048
  fire_reward: -1813.36
  survival_pct: 70.78
  global_health: 41.79
- step: 135168
  fire_reward: -1603.98
  survival_pct: 71.81
  global_health: 41.96
- step: 140288
  fire_reward: -1627.75
  survival_pct: 71.76
  global_health: 41.88
- step: 145408
  fire_reward: -1633.8
  survival_pct: 71.65
  global_health: 41.92
- step: 150528
  fire_reward: -1514.56
  survival_pct: 72.2
  global_health: 41.54
- step: 155648
  fire_reward: -1596.78
  survival_pct: 72.14
  global_health: 42.99
- step: 160768
  fire_reward: -1561.52
  survival_pct: 72.22
  global_health: 42.4
- step: 165888
  fire_reward: -1355.5
  survival_pct: 73.44
  global_health: 43.12
- step: 171008
  fire_reward: -1464.92
  survival_pct: 72.78
  global_health: 42.57
- step: 175104
  fire_reward: -1543.21
  survival_pct: 72.43
  global_health: 42.61
- step: 180224
  fire_reward: -1327.26
  survival_pct: 73.92
  global_health: 43.86
- step: 185344
  fire_reward: -1307.12
  survival_pct: 74.31
  global_health: 44.15
- step: 190464
  fire_reward: -1395.29
  survival_pct: 73.25
  global_health: 42.98
- step: 195584
  fire_reward: -1202.68
  survival_pct: 75.02
  global_health: 43.84
- step: 200704
  fire_reward: -1241.18
  survival_pct: 74.26
  global_health: 43.54
- step: 205824
  fire_reward: -1309.22
  survival_pct: 74.28
  global_health: 43.58
- step: 210944
  fire_reward: -1216.47
  survival_pct: 74.51
  global_health: 43.91
- step: 215040
  fire_reward: -1341.69
  survival_pct: 73.75
  global_health: 43.31
- step: 220160
  fire_reward: -1037.89
  survival_pct: 75.51
  global_health: 43.82
- step: 225280
  fire_reward: -1111.7
  survival_pct: 75.19
  global_health: 44.19
- step: 230400
  fire_reward: -1069.35
  survival_pct: 75.64
  global_health: 44.49
- step: 235520
  fire_reward: -1096.2
  survival_pct: 75.49
  global_health: 44.89
- step: 240640
  fire_reward: -924.9
  survival_pct: 76.52
  global_health: 44.95
- step: 245760
  fire_reward: -1072.41
  survival_pct: 75.54
  global_health: 44.13
- step: 250880
  fire_reward: -757.89
  survival_pct: 77.61
  global_health: 45.05
- step: 256000
  fire_reward: -783.47
  survival_pct: 77.56
  global_health: 45.09
- step: 260096
  fire_reward: -763.12
  survival_pct: 77.58
  global_health: 45.1
- step: 265216
  fire_reward: -748.22
  survival_pct: 77.4
  global_health: 45.31
- step: 270336
  fire_reward: -684.95
  survival_pct: 77.86
  global_health: 45.15
- step: 275456
  fire_reward: -802.86
  survival_pct: 77.32
  global_health: 45.49
- step: 280576
  fire_reward: -701.1
  survival_pct: 77.7
  global_health: 45.3
- step: 285696
  fire_reward: -713.52
  survival_pct: 77.69
  global_health: 44.81
- step: 290816
  fire_reward: -531.33
  survival_pct: 78.86
  global_health: 45.72
- step: 295936
  fire_reward: -507.85
  survival_pct: 78.96
  global_health: 45.43
- step: 300032
  fire_reward: -761.33
  survival_pct: 77.54
  global_health: 45.0
- step: 305152
  fire_reward: -353.41
  survival_pct: 80.0
  global_health: 46.25
- step: 310272
  fire_reward: -720.9
  survival_pct: 77.61
  global_health: 44.92
- step: 315392
  fire_reward: -622.8
  survival_pct: 78.17
  global_health: 45.28
- step: 320512
  fire_reward: -550.09
  survival_pct: 78.63
  global_health: 45.36
- step: 325632
  fire_reward: -655.19
  survival_pct: 78.37
  global_health: 45.45
- step: 330752
  fire_reward: -704.48
  survival_pct: 77.48
  global_health: 44.63
- step: 335872
  fire_reward: -592.32
  survival_pct: 78.4
  global_health: 45.2
- step: 340992
  fire_reward: -543.2
  survival_pct: 79.07
  global_health: 46.05
- step: 345088
  fire_reward: -851.29
  survival_pct: 76.94
  global_health: 44.74
- step: 350208
  fire_reward: -641.77
  survival_pct: 78.32
  global_health: 45.35
- step: 355328
  fire_reward: -461.87
  survival_pct: 79.15
  global_health: 45.24
- step: 360448
  fire_reward: -457.42
  survival_pct: 79.18
  global_health: 45.66
- step: 365568
  fire_reward: -535.15
  survival_pct: 78.78
  global_health: 45.09
- step: 370688
  fire_reward: -311.89
  survival_pct: 80.09
  global_health: 46.2
- step: 375808
  fire_reward: -212.81
  survival_pct: 81.02
  global_health: 46.22
- step: 380928
  fire_reward: -441.53
  survival_pct: 79.46
  global_health: 45.6
- step: 385024
  fire_reward: -502.91
  survival_pct: 78.97
  global_health: 45.11
- step: 390144
  fire_reward: -444.21
  survival_pct: 79.49
  global_health: 45.68
- step: 395264
  fire_reward: -219.13
  survival_pct: 80.68
  global_health: 45.97
- step: 400384
  fire_reward: -236.49
  survival_pct: 80.91
  global_health: 46.52
- step: 405504
  fire_reward: -346.43
  survival_pct: 80.06
  global_health: 45.66
- step: 410624
  fire_reward: -215.38
  survival_pct: 80.77
  global_health: 45.81
- step: 415744
  fire_reward: -334.21
  survival_pct: 80.29
  global_health: 45.64
- step: 420096
  fire_reward: -159.89
  survival_pct: 81.05
  global_health: 45.92
- step: 425216
  fire_reward: -99.49
  survival_pct: 81.53
  global_health: 45.9
- step: 430336
  fire_reward: -95.57
  survival_pct: 81.5
  global_health: 45.78
- step: 435456
  fire_reward: 74.38
  survival_pct: 82.94
  global_health: 46.78
- step: 440576
  fire_reward: -7.04
  survival_pct: 82.34
  global_health: 46.64
- step: 445696
  fire_reward: 82.81
  survival_pct: 82.42
  global_health: 46.14
- step: 450816
  fire_reward: 122.99
  survival_pct: 83.04
  global_health: 46.81
- step: 455936
  fire_reward: 141.17
  survival_pct: 82.95
  global_health: 46.7
- step: 460032
  fire_reward: 107.62
  survival_pct: 82.94
  global_health: 46.69
- step: 465152
  fire_reward: 129.59
  survival_pct: 82.65
  global_health: 46.45
- step: 470272
  fire_reward: 268.26
  survival_pct: 83.91
  global_health: 47.23
- step: 475392
  fire_reward: 138.89
  survival_pct: 82.94
  global_health: 46.65
- step: 480512
  fire_reward: 188.35
  survival_pct: 83.32
  global_health: 46.93
- step: 485632
  fire_reward: 297.14
  survival_pct: 84.19
  global_health: 47.02
- step: 490752
  fire_reward: 456.45
  survival_pct: 84.85
  global_health: 47.25
- step: 495872
  fire_reward: 356.0
  survival_pct: 84.23
  global_health: 47.69
- step: 500992
  fire_reward: 430.54
  survival_pct: 85.03
  global_health: 47.61
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: false
  window_start_step: 400793
  window_end_step: 500992
  summaries: 20
  change: 711.573
  change_ci95:
  - 603.44
  - 819.707
  rise: 5430.249
commit: 30472a049572cc309dee72879d26e252d4f8bae2
evaluated_at_commit: 646f886991c4c6b0d28a4cac928684a39539f966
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
  - fire-agent:arlr-o-adversary
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:arlr-o-adversary
    n: 20
    survival_pct: 89.833
    survival_pct_sem: 1.209
    global_health: 51.539
    global_health_sem: 0.759
    fire_deaths: 1.95
    smoke_deaths: 4.15
    difficulty: 2287.573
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
    fire: fire-agent:arlr-o-adversary
    n: 20
    survival_pct: 93.833
    survival_pct_sem: 0.898
    global_health: 55.353
    global_health_sem: 0.929
    fire_deaths: 0.7
    smoke_deaths: 3.0
    difficulty: 2135.633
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
    fire: fire-agent:arlr-o-adversary
    n: 20
    survival_pct: 94.083
    survival_pct_sem: 0.842
    global_health: 55.907
    global_health_sem: 0.849
    fire_deaths: 1.0
    smoke_deaths: 2.55
    difficulty: 2220.937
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
shipped_at: '2026-12-24T05:44:19+00:00'
