format: firescape-fire-agent-card v1
name: vs-arlr-b-clone
note: 'PPO on eq. 10 against the arlr-b-clone robots (ARLR-B''s robots cloned from
  the planner, the shipped clone) on the world after 0.2.0: 67,584 robot env steps,
  8,600 fire decisions, trained with --until-flat (max 700,000) and stopped at the
  first summary where the card''s plateau test called its reward curve flat (change
  -7, 95 % -260 to +247, bound 288). Trained on in a copy to 145,000 env steps, the
  reward''s level barely moved (the change over the last fifth stayed within -215
  to +238 of a rise of about 2,900) and the test called it flat at 37 of the next
  76 summaries. Trained against arlr-b-clone for the cross-play test of ARLR-B-clone
  against RLR-B-clone.'
trained_against: arlr-b-clone
fire_agent:
  file: fire_agent.pt
  sha256: a434b63d915d626a2b4ec71e58b19b7b0dde03fa9f87c37d7d449b2145b71ae2
  step: 67584
  decisions: 8600
  source: fa-arlr-b-clone-s0/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-arlr-b-clone-s0
  seed: 0
  env_steps: 67584
  decisions: 8600
  updates: 17
  wall_time_s: 246.0
  config:
    against: arlr-b-clone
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
  fire_reward: -1082.44
  survival_pct: 75.74
  global_health: 46.78
- step: 2048
  fire_reward: -1036.66
  survival_pct: 76.15
  global_health: 47.89
- step: 3072
  fire_reward: -1385.7
  survival_pct: 73.33
  global_health: 45.26
- step: 4096
  fire_reward: -1413.92
  survival_pct: 74.4
  global_health: 46.29
- step: 5120
  fire_reward: 30.05
  survival_pct: 83.83
  global_health: 51.29
- step: 6144
  fire_reward: -1425.29
  survival_pct: 74.37
  global_health: 46.91
- step: 7168
  fire_reward: -300.3
  survival_pct: 80.95
  global_health: 49.93
- step: 8192
  fire_reward: 888.51
  survival_pct: 88.14
  global_health: 52.23
- step: 9216
  fire_reward: -112.76
  survival_pct: 81.67
  global_health: 49.4
- step: 10240
  fire_reward: 320.17
  survival_pct: 85.0
  global_health: 52.12
- step: 11264
  fire_reward: 93.42
  survival_pct: 83.81
  global_health: 50.9
- step: 12288
  fire_reward: -1237.43
  survival_pct: 74.89
  global_health: 46.84
- step: 13312
  fire_reward: -400.39
  survival_pct: 81.03
  global_health: 49.37
- step: 14336
  fire_reward: 1044.02
  survival_pct: 90.0
  global_health: 54.56
- step: 15360
  fire_reward: 441.55
  survival_pct: 85.83
  global_health: 51.68
- step: 16384
  fire_reward: 772.22
  survival_pct: 88.82
  global_health: 53.57
- step: 17408
  fire_reward: 856.05
  survival_pct: 88.78
  global_health: 53.9
- step: 18432
  fire_reward: -9.01
  survival_pct: 83.89
  global_health: 51.17
- step: 19456
  fire_reward: 892.42
  survival_pct: 88.65
  global_health: 52.59
- step: 20480
  fire_reward: 650.11
  survival_pct: 87.33
  global_health: 52.79
- step: 21504
  fire_reward: 355.14
  survival_pct: 85.22
  global_health: 50.78
- step: 22528
  fire_reward: 1453.15
  survival_pct: 92.05
  global_health: 54.32
- step: 23552
  fire_reward: 1040.79
  survival_pct: 90.12
  global_health: 53.91
- step: 24576
  fire_reward: 1086.93
  survival_pct: 89.56
  global_health: 53.53
- step: 25600
  fire_reward: 407.6
  survival_pct: 85.11
  global_health: 51.93
- step: 26624
  fire_reward: 765.67
  survival_pct: 88.59
  global_health: 52.91
- step: 27648
  fire_reward: 458.24
  survival_pct: 85.44
  global_health: 50.78
- step: 28672
  fire_reward: 490.81
  survival_pct: 85.67
  global_health: 51.79
- step: 29696
  fire_reward: 862.55
  survival_pct: 88.44
  global_health: 52.62
- step: 30720
  fire_reward: 1900.93
  survival_pct: 94.87
  global_health: 55.54
- step: 31744
  fire_reward: 1401.15
  survival_pct: 90.83
  global_health: 53.28
- step: 32768
  fire_reward: 1027.23
  survival_pct: 89.44
  global_health: 54.09
- step: 33792
  fire_reward: 1105.23
  survival_pct: 89.88
  global_health: 54.15
- step: 34816
  fire_reward: 438.99
  survival_pct: 85.36
  global_health: 50.58
- step: 35840
  fire_reward: 1281.46
  survival_pct: 91.0
  global_health: 53.53
- step: 36864
  fire_reward: 1418.97
  survival_pct: 91.67
  global_health: 53.77
- step: 37888
  fire_reward: 1369.04
  survival_pct: 91.37
  global_health: 53.72
- step: 38912
  fire_reward: 1925.08
  survival_pct: 94.07
  global_health: 55.2
- step: 39936
  fire_reward: 1499.51
  survival_pct: 92.29
  global_health: 54.19
- step: 40960
  fire_reward: 1199.5
  survival_pct: 90.93
  global_health: 54.25
- step: 41984
  fire_reward: 1597.15
  survival_pct: 92.56
  global_health: 54.38
- step: 43008
  fire_reward: 1670.37
  survival_pct: 94.11
  global_health: 55.4
- step: 44032
  fire_reward: 1570.82
  survival_pct: 93.12
  global_health: 55.47
- step: 45056
  fire_reward: 1699.99
  survival_pct: 93.67
  global_health: 55.59
- step: 46080
  fire_reward: 1665.71
  survival_pct: 93.59
  global_health: 55.28
- step: 47104
  fire_reward: 1721.51
  survival_pct: 94.06
  global_health: 56.5
- step: 48128
  fire_reward: 1437.66
  survival_pct: 92.37
  global_health: 54.52
- step: 49152
  fire_reward: 1737.85
  survival_pct: 93.59
  global_health: 56.36
- step: 50176
  fire_reward: 1908.91
  survival_pct: 94.74
  global_health: 56.24
- step: 51200
  fire_reward: 1399.44
  survival_pct: 91.67
  global_health: 54.79
- step: 52224
  fire_reward: 1487.01
  survival_pct: 92.28
  global_health: 54.95
- step: 53248
  fire_reward: 1583.47
  survival_pct: 92.92
  global_health: 54.96
- step: 54272
  fire_reward: 1970.96
  survival_pct: 96.15
  global_health: 57.61
- step: 55296
  fire_reward: 1703.65
  survival_pct: 93.67
  global_health: 54.39
- step: 56320
  fire_reward: 1826.12
  survival_pct: 94.81
  global_health: 56.14
- step: 57344
  fire_reward: 1619.37
  survival_pct: 93.23
  global_health: 55.42
- step: 58368
  fire_reward: 1621.32
  survival_pct: 92.78
  global_health: 54.03
- step: 59392
  fire_reward: 1881.59
  survival_pct: 94.9
  global_health: 55.73
- step: 60416
  fire_reward: 1903.02
  survival_pct: 94.69
  global_health: 54.35
- step: 61440
  fire_reward: 1755.63
  survival_pct: 94.17
  global_health: 55.21
- step: 62464
  fire_reward: 1837.98
  survival_pct: 94.24
  global_health: 54.8
- step: 63488
  fire_reward: 2014.1
  survival_pct: 95.11
  global_health: 55.7
- step: 64512
  fire_reward: 1604.27
  survival_pct: 93.06
  global_health: 54.88
- step: 65536
  fire_reward: 1879.92
  survival_pct: 94.48
  global_health: 55.94
- step: 66560
  fire_reward: 1751.17
  survival_pct: 93.73
  global_health: 53.92
- step: 67584
  fire_reward: 1754.27
  survival_pct: 93.75
  global_health: 54.66
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 54067
  window_end_step: 67584
  summaries: 14
  change: -6.573
  change_ci95:
  - -260.242
  - 247.095
  rise: 2876.966
commit: 9327bd0914414eb8199dd0880ba0791e4a51642c
evaluated_at_commit: cdcba200f61aa796f2040baf22835ab0147305f3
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
  - arlr-b-clone
  fires:
  - fire-agent:vs-arlr-b-clone
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-arlr-b-clone
    n: 20
    survival_pct: 90.333
    survival_pct_sem: 1.387
    global_health: 51.871
    global_health_sem: 0.847
    fire_deaths: 1.2
    smoke_deaths: 4.6
    difficulty: 2193.368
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
    fire: fire-agent:vs-arlr-b-clone
    n: 20
    survival_pct: 93.25
    survival_pct_sem: 1.493
    global_health: 55.043
    global_health_sem: 0.951
    fire_deaths: 1.0
    smoke_deaths: 3.05
    difficulty: 2183.543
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
    fire: fire-agent:vs-arlr-b-clone
    n: 20
    survival_pct: 93.333
    survival_pct_sem: 1.373
    global_health: 55.875
    global_health_sem: 0.895
    fire_deaths: 0.95
    smoke_deaths: 3.05
    difficulty: 2161.848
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
  - strategy: arlr-b-clone
    fire: fire-agent:vs-arlr-b-clone
    n: 20
    survival_pct: 90.917
    survival_pct_sem: 2.563
    global_health: 54.018
    global_health_sem: 1.348
    fire_deaths: 2.2
    smoke_deaths: 3.25
    difficulty: 2240.248
  - strategy: arlr-b-clone
    fire: random
    n: 20
    survival_pct: 79.0
    survival_pct_sem: 4.357
    global_health: 48.198
    global_health_sem: 2.412
    fire_deaths: 7.05
    smoke_deaths: 5.55
    difficulty: 4471.246
shipped_at: '2026-12-24T14:48:33+00:00'
