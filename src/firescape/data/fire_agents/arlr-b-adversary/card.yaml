format: firescape-fire-agent-card v1
name: arlr-b-adversary
note: 'ARLR-B''s own adversary: the PPO fire agent (eq. 10) co-trained with the from-scratch
  arlr-b robots for 526,336 env steps on the 0.2.0 world (stage 1 of issue 27). Co-trained,
  so its reward curve follows the robots'' learning; by the plateau test it is flat
  over the last fifth of the run (the robots'' own curve was rising slowly then).'
trained_against: co-trained
fire_agent:
  file: fire_agent.pt
  sha256: 0fd3d68e26ef69a77e67634dfecd56e33f9a922e6d90563f24b30fae068b0679
  step: 526336
  decisions: -1
  source: arlr-b-scratch-s0/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: arlr-b-scratch-s0
  seed: 0
  env_steps: 526336
  decisions: -1
  updates: 63
  wall_time_s: 5419.5
  config:
    env:
      building: null
      fire: adversary
      level: L3
      reward: basic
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
  fire_reward: -4988.28
  survival_pct: 49.95
  global_health: 30.13
- step: 10240
  fire_reward: -4857.32
  survival_pct: 50.93
  global_health: 30.34
- step: 15360
  fire_reward: -4644.53
  survival_pct: 52.12
  global_health: 31.09
- step: 20480
  fire_reward: -4936.14
  survival_pct: 50.2
  global_health: 29.99
- step: 25600
  fire_reward: -4724.86
  survival_pct: 51.45
  global_health: 31.25
- step: 30720
  fire_reward: -3815.37
  survival_pct: 57.27
  global_health: 33.7
- step: 35840
  fire_reward: -4128.73
  survival_pct: 55.43
  global_health: 32.82
- step: 40960
  fire_reward: -4358.66
  survival_pct: 54.16
  global_health: 33.06
- step: 45056
  fire_reward: -3731.24
  survival_pct: 58.13
  global_health: 35.16
- step: 50176
  fire_reward: -3876.06
  survival_pct: 57.12
  global_health: 33.69
- step: 55296
  fire_reward: -3646.19
  survival_pct: 58.18
  global_health: 33.84
- step: 60416
  fire_reward: -3347.21
  survival_pct: 60.64
  global_health: 36.32
- step: 65536
  fire_reward: -3290.99
  survival_pct: 60.65
  global_health: 36.24
- step: 70656
  fire_reward: -2944.92
  survival_pct: 63.37
  global_health: 37.69
- step: 75776
  fire_reward: -2822.52
  survival_pct: 63.73
  global_health: 37.27
- step: 80896
  fire_reward: -2201.7
  survival_pct: 68.0
  global_health: 40.04
- step: 86016
  fire_reward: -2263.27
  survival_pct: 67.36
  global_health: 39.27
- step: 90112
  fire_reward: -2010.88
  survival_pct: 68.86
  global_health: 40.58
- step: 95232
  fire_reward: -1775.61
  survival_pct: 70.77
  global_health: 41.67
- step: 100352
  fire_reward: -1544.52
  survival_pct: 71.98
  global_health: 41.82
- step: 105472
  fire_reward: -1615.13
  survival_pct: 71.82
  global_health: 42.78
- step: 110592
  fire_reward: -1729.38
  survival_pct: 71.3
  global_health: 42.46
- step: 115712
  fire_reward: -1593.59
  survival_pct: 72.14
  global_health: 43.09
- step: 120832
  fire_reward: -1435.72
  survival_pct: 72.96
  global_health: 43.41
- step: 125952
  fire_reward: -1456.74
  survival_pct: 73.03
  global_health: 43.48
- step: 130048
  fire_reward: -1239.49
  survival_pct: 74.31
  global_health: 43.5
- step: 135168
  fire_reward: -1360.89
  survival_pct: 73.78
  global_health: 43.28
- step: 140288
  fire_reward: -1018.01
  survival_pct: 75.72
  global_health: 44.33
- step: 145408
  fire_reward: -1239.29
  survival_pct: 74.34
  global_health: 43.43
- step: 150528
  fire_reward: -1283.5
  survival_pct: 74.34
  global_health: 44.01
- step: 155648
  fire_reward: -1354.84
  survival_pct: 73.87
  global_health: 43.87
- step: 160768
  fire_reward: -1237.47
  survival_pct: 74.29
  global_health: 43.88
- step: 165888
  fire_reward: -1183.63
  survival_pct: 74.68
  global_health: 44.34
- step: 171008
  fire_reward: -1153.42
  survival_pct: 74.97
  global_health: 44.57
- step: 175104
  fire_reward: -1253.7
  survival_pct: 74.27
  global_health: 43.69
- step: 180224
  fire_reward: -1013.51
  survival_pct: 75.89
  global_health: 44.4
- step: 185344
  fire_reward: -1474.3
  survival_pct: 72.89
  global_health: 43.04
- step: 190464
  fire_reward: -1300.01
  survival_pct: 74.06
  global_health: 43.43
- step: 195584
  fire_reward: -1314.34
  survival_pct: 74.1
  global_health: 44.06
- step: 200704
  fire_reward: -1462.62
  survival_pct: 73.35
  global_health: 43.51
- step: 205824
  fire_reward: -1170.05
  survival_pct: 75.12
  global_health: 44.36
- step: 210944
  fire_reward: -1275.04
  survival_pct: 74.54
  global_health: 44.48
- step: 215040
  fire_reward: -1239.6
  survival_pct: 74.43
  global_health: 43.71
- step: 220160
  fire_reward: -1145.83
  survival_pct: 75.28
  global_health: 44.44
- step: 225280
  fire_reward: -1089.96
  survival_pct: 75.28
  global_health: 44.32
- step: 230400
  fire_reward: -1102.71
  survival_pct: 75.65
  global_health: 45.14
- step: 235520
  fire_reward: -971.64
  survival_pct: 76.36
  global_health: 44.98
- step: 240640
  fire_reward: -1106.45
  survival_pct: 75.19
  global_health: 44.2
- step: 245760
  fire_reward: -939.22
  survival_pct: 76.25
  global_health: 44.29
- step: 250880
  fire_reward: -795.93
  survival_pct: 77.1
  global_health: 44.64
- step: 256000
  fire_reward: -803.67
  survival_pct: 77.04
  global_health: 44.47
- step: 260096
  fire_reward: -904.16
  survival_pct: 76.41
  global_health: 44.48
- step: 265216
  fire_reward: -1103.04
  survival_pct: 75.07
  global_health: 44.2
- step: 270336
  fire_reward: -1025.77
  survival_pct: 75.56
  global_health: 44.15
- step: 275456
  fire_reward: -860.12
  survival_pct: 76.95
  global_health: 44.76
- step: 280576
  fire_reward: -1118.9
  survival_pct: 75.39
  global_health: 44.15
- step: 285696
  fire_reward: -764.77
  survival_pct: 77.6
  global_health: 45.43
- step: 290816
  fire_reward: -801.94
  survival_pct: 77.23
  global_health: 44.83
- step: 295936
  fire_reward: -817.28
  survival_pct: 77.04
  global_health: 44.35
- step: 300032
  fire_reward: -815.94
  survival_pct: 77.12
  global_health: 45.28
- step: 305152
  fire_reward: -876.1
  survival_pct: 76.91
  global_health: 44.82
- step: 310272
  fire_reward: -850.93
  survival_pct: 77.04
  global_health: 44.83
- step: 315392
  fire_reward: -953.57
  survival_pct: 76.11
  global_health: 44.41
- step: 320512
  fire_reward: -759.66
  survival_pct: 77.7
  global_health: 45.53
- step: 325632
  fire_reward: -1057.61
  survival_pct: 75.69
  global_health: 44.74
- step: 330752
  fire_reward: -805.83
  survival_pct: 77.32
  global_health: 44.92
- step: 335872
  fire_reward: -848.43
  survival_pct: 76.91
  global_health: 44.95
- step: 340992
  fire_reward: -845.37
  survival_pct: 76.9
  global_health: 44.84
- step: 345088
  fire_reward: -659.83
  survival_pct: 78.09
  global_health: 45.54
- step: 350208
  fire_reward: -914.39
  survival_pct: 76.51
  global_health: 44.85
- step: 355328
  fire_reward: -849.59
  survival_pct: 76.81
  global_health: 44.68
- step: 360448
  fire_reward: -845.46
  survival_pct: 77.02
  global_health: 44.85
- step: 365568
  fire_reward: -635.5
  survival_pct: 78.29
  global_health: 45.2
- step: 370688
  fire_reward: -916.52
  survival_pct: 76.5
  global_health: 44.74
- step: 375808
  fire_reward: -895.28
  survival_pct: 76.91
  global_health: 44.7
- step: 380928
  fire_reward: -579.58
  survival_pct: 78.47
  global_health: 45.55
- step: 385024
  fire_reward: -732.21
  survival_pct: 77.71
  global_health: 45.37
- step: 390144
  fire_reward: -824.58
  survival_pct: 77.21
  global_health: 45.07
- step: 395264
  fire_reward: -845.61
  survival_pct: 76.94
  global_health: 44.94
- step: 400384
  fire_reward: -642.41
  survival_pct: 78.12
  global_health: 45.25
- step: 405504
  fire_reward: -688.85
  survival_pct: 77.79
  global_health: 45.17
- step: 410624
  fire_reward: -708.36
  survival_pct: 77.54
  global_health: 45.23
- step: 415744
  fire_reward: -496.91
  survival_pct: 79.02
  global_health: 45.82
- step: 420864
  fire_reward: -762.69
  survival_pct: 77.58
  global_health: 45.16
- step: 425984
  fire_reward: -796.87
  survival_pct: 77.28
  global_health: 44.9
- step: 430080
  fire_reward: -383.34
  survival_pct: 79.84
  global_health: 45.32
- step: 435200
  fire_reward: -753.39
  survival_pct: 77.46
  global_health: 45.45
- step: 440320
  fire_reward: -679.29
  survival_pct: 77.84
  global_health: 45.25
- step: 445440
  fire_reward: -677.93
  survival_pct: 78.0
  global_health: 45.6
- step: 450560
  fire_reward: -654.78
  survival_pct: 78.08
  global_health: 45.25
- step: 455680
  fire_reward: -742.59
  survival_pct: 77.44
  global_health: 45.29
- step: 460800
  fire_reward: -509.9
  survival_pct: 79.13
  global_health: 45.79
- step: 465920
  fire_reward: -814.14
  survival_pct: 77.0
  global_health: 45.05
- step: 470016
  fire_reward: -861.26
  survival_pct: 76.91
  global_health: 45.01
- step: 475136
  fire_reward: -749.0
  survival_pct: 77.73
  global_health: 45.74
- step: 480256
  fire_reward: -632.26
  survival_pct: 78.45
  global_health: 46.09
- step: 485376
  fire_reward: -562.38
  survival_pct: 78.93
  global_health: 46.25
- step: 490496
  fire_reward: -787.88
  survival_pct: 77.08
  global_health: 44.79
- step: 495616
  fire_reward: -1041.25
  survival_pct: 75.99
  global_health: 45.18
- step: 500736
  fire_reward: -612.17
  survival_pct: 78.47
  global_health: 45.56
- step: 505856
  fire_reward: -601.01
  survival_pct: 78.55
  global_health: 45.96
- step: 510976
  fire_reward: -505.26
  survival_pct: 79.13
  global_health: 45.71
- step: 515072
  fire_reward: -845.97
  survival_pct: 77.17
  global_health: 45.04
- step: 520192
  fire_reward: -792.7
  survival_pct: 77.39
  global_health: 44.99
- step: 525312
  fire_reward: -685.65
  survival_pct: 77.8
  global_health: 45.22
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 420249
  window_end_step: 525312
  summaries: 22
  change: -48.174
  change_ci95:
  - -262.415
  - 166.067
  rise: 4285.93
commit: d3af4486032c358ef707005879251297a010e47f
evaluated_at_commit: be470ac4f941fbd9dd7de4439980a3326fc47578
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
  - arlr-b
  fires:
  - fire-agent:arlr-b-adversary
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:arlr-b-adversary
    n: 20
    survival_pct: 90.75
    survival_pct_sem: 1.354
    global_health: 51.634
    global_health_sem: 0.944
    fire_deaths: 1.6
    smoke_deaths: 3.95
    difficulty: 2306.69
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
    fire: fire-agent:arlr-b-adversary
    n: 20
    survival_pct: 92.917
    survival_pct_sem: 1.178
    global_health: 55.225
    global_health_sem: 0.957
    fire_deaths: 1.5
    smoke_deaths: 2.75
    difficulty: 2268.334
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
    fire: fire-agent:arlr-b-adversary
    n: 20
    survival_pct: 93.667
    survival_pct_sem: 1.328
    global_health: 55.973
    global_health_sem: 0.904
    fire_deaths: 1.45
    smoke_deaths: 2.35
    difficulty: 2184.547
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
  - strategy: arlr-b
    fire: fire-agent:arlr-b-adversary
    n: 20
    survival_pct: 77.167
    survival_pct_sem: 2.038
    global_health: 46.244
    global_health_sem: 1.184
    fire_deaths: 4.4
    smoke_deaths: 9.3
    difficulty: 2220.781
  - strategy: arlr-b
    fire: random
    n: 20
    survival_pct: 65.25
    survival_pct_sem: 4.036
    global_health: 40.597
    global_health_sem: 2.111
    fire_deaths: 9.3
    smoke_deaths: 11.55
    difficulty: 4544.569
shipped_at: '2026-12-24T09:33:20+00:00'
