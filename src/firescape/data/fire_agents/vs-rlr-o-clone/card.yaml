format: firescape-fire-agent-card v1
name: vs-rlr-o-clone
note: 'PPO on eq. 10 against the rlr-o-clone robots (RLR-O cloned from the planner,
  the shipped clone) on the world after 0.2.0: 149,504 robot env steps, 20,777 fire
  decisions, trained with --until-flat (max 700,000) and stopped at the first summary
  where the card''s plateau test called its reward curve flat (change +5, 95 % -185
  to +194, bound 198). The verdict flickers: trained on to 198,000 env steps in a
  copy, the test called the curve flat at 7 of the 47 summaries after 149,504, while
  the change over the last fifth stayed within -132 to +124 of a rise of about 1,980
  (under 7 %). Trained against rlr-o-clone for the cross-play test of ARLR-O-clone
  against RLR-O-clone.'
trained_against: rlr-o-clone
fire_agent:
  file: fire_agent.pt
  sha256: a0a1ff23f3f999747359f67c2a36ae2cb701ece9b7ad1a4d9945e5f668bf5601
  step: 149504
  decisions: 20777
  source: fa-rlr-o-clone-s0/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-rlr-o-clone-s0
  seed: 0
  env_steps: 149504
  decisions: 20777
  updates: 40
  wall_time_s: 2163.8
  config:
    against: rlr-o-clone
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
  fire_reward: -35.8
  survival_pct: 82.92
  global_health: 49.34
- step: 2048
  fire_reward: 120.85
  survival_pct: 83.11
  global_health: 49.62
- step: 3072
  fire_reward: -185.15
  survival_pct: 82.45
  global_health: 51.1
- step: 4096
  fire_reward: 622.58
  survival_pct: 87.14
  global_health: 52.88
- step: 5120
  fire_reward: -806.67
  survival_pct: 79.0
  global_health: 48.83
- step: 6144
  fire_reward: 903.55
  survival_pct: 89.58
  global_health: 55.37
- step: 7168
  fire_reward: 310.09
  survival_pct: 85.0
  global_health: 50.76
- step: 8192
  fire_reward: -93.44
  survival_pct: 83.06
  global_health: 50.26
- step: 9216
  fire_reward: 280.07
  survival_pct: 85.29
  global_health: 51.68
- step: 10240
  fire_reward: -409.62
  survival_pct: 80.1
  global_health: 48.98
- step: 11264
  fire_reward: 469.08
  survival_pct: 86.67
  global_health: 52.73
- step: 12288
  fire_reward: -310.92
  survival_pct: 80.74
  global_health: 48.53
- step: 13312
  fire_reward: 1264.66
  survival_pct: 91.23
  global_health: 54.84
- step: 14336
  fire_reward: -24.43
  survival_pct: 82.94
  global_health: 50.53
- step: 15360
  fire_reward: 1115.15
  survival_pct: 90.31
  global_health: 53.73
- step: 16384
  fire_reward: 475.84
  survival_pct: 85.76
  global_health: 52.13
- step: 17408
  fire_reward: 148.05
  survival_pct: 84.07
  global_health: 51.13
- step: 18432
  fire_reward: 775.29
  survival_pct: 88.63
  global_health: 53.65
- step: 19456
  fire_reward: 1148.57
  survival_pct: 89.51
  global_health: 53.09
- step: 20480
  fire_reward: -252.36
  survival_pct: 80.56
  global_health: 48.5
- step: 21504
  fire_reward: 971.01
  survival_pct: 90.09
  global_health: 54.79
- step: 22528
  fire_reward: 1052.88
  survival_pct: 89.9
  global_health: 54.73
- step: 23552
  fire_reward: 461.38
  survival_pct: 85.6
  global_health: 51.95
- step: 24576
  fire_reward: 1146.79
  survival_pct: 91.15
  global_health: 53.17
- step: 25600
  fire_reward: 1543.23
  survival_pct: 93.23
  global_health: 55.23
- step: 26624
  fire_reward: 1645.35
  survival_pct: 93.24
  global_health: 54.18
- step: 27648
  fire_reward: 1921.94
  survival_pct: 95.42
  global_health: 55.43
- step: 28672
  fire_reward: 1775.12
  survival_pct: 93.85
  global_health: 54.8
- step: 29696
  fire_reward: 1339.12
  survival_pct: 91.87
  global_health: 54.95
- step: 30720
  fire_reward: 1595.76
  survival_pct: 93.25
  global_health: 56.19
- step: 31744
  fire_reward: 1703.16
  survival_pct: 93.85
  global_health: 54.6
- step: 32768
  fire_reward: 1540.97
  survival_pct: 92.81
  global_health: 55.16
- step: 33792
  fire_reward: 1485.35
  survival_pct: 92.4
  global_health: 53.87
- step: 34816
  fire_reward: 1593.81
  survival_pct: 93.82
  global_health: 56.08
- step: 35840
  fire_reward: 1436.97
  survival_pct: 91.85
  global_health: 53.3
- step: 36864
  fire_reward: 1850.95
  survival_pct: 95.0
  global_health: 56.33
- step: 37888
  fire_reward: 1420.62
  survival_pct: 92.02
  global_health: 53.92
- step: 38912
  fire_reward: 1731.82
  survival_pct: 94.39
  global_health: 55.86
- step: 39936
  fire_reward: 1993.79
  survival_pct: 95.1
  global_health: 55.78
- step: 40960
  fire_reward: 1773.64
  survival_pct: 94.05
  global_health: 55.07
- step: 41984
  fire_reward: 2036.76
  survival_pct: 96.52
  global_health: 58.02
- step: 43008
  fire_reward: 1707.53
  survival_pct: 93.82
  global_health: 56.18
- step: 44032
  fire_reward: 1436.87
  survival_pct: 91.33
  global_health: 53.55
- step: 45056
  fire_reward: 1825.04
  survival_pct: 94.39
  global_health: 56.85
- step: 46080
  fire_reward: 1657.54
  survival_pct: 93.75
  global_health: 56.62
- step: 47104
  fire_reward: 1904.05
  survival_pct: 95.73
  global_health: 56.62
- step: 48128
  fire_reward: 1694.87
  survival_pct: 93.7
  global_health: 55.13
- step: 49152
  fire_reward: 2062.55
  survival_pct: 95.79
  global_health: 55.59
- step: 50176
  fire_reward: 1749.0
  survival_pct: 94.11
  global_health: 54.86
- step: 51200
  fire_reward: 1873.75
  survival_pct: 94.58
  global_health: 55.18
- step: 52224
  fire_reward: 2113.24
  survival_pct: 95.98
  global_health: 55.92
- step: 53248
  fire_reward: 1885.32
  survival_pct: 95.67
  global_health: 56.86
- step: 54272
  fire_reward: 1934.28
  survival_pct: 95.29
  global_health: 55.38
- step: 55296
  fire_reward: 2001.38
  survival_pct: 95.59
  global_health: 56.13
- step: 56320
  fire_reward: 1730.85
  survival_pct: 94.07
  global_health: 56.04
- step: 57344
  fire_reward: 2022.38
  survival_pct: 95.39
  global_health: 55.6
- step: 58368
  fire_reward: 1275.86
  survival_pct: 91.04
  global_health: 53.71
- step: 59392
  fire_reward: 2120.85
  survival_pct: 96.15
  global_health: 56.42
- step: 60416
  fire_reward: 2081.82
  survival_pct: 96.41
  global_health: 57.49
- step: 61440
  fire_reward: 2001.7
  survival_pct: 95.18
  global_health: 55.77
- step: 62464
  fire_reward: 1713.81
  survival_pct: 93.43
  global_health: 54.82
- step: 63488
  fire_reward: 1800.45
  survival_pct: 94.81
  global_health: 56.09
- step: 64512
  fire_reward: 1988.83
  survival_pct: 95.13
  global_health: 55.23
- step: 65536
  fire_reward: 1571.44
  survival_pct: 92.92
  global_health: 54.45
- step: 66560
  fire_reward: 1906.75
  survival_pct: 94.61
  global_health: 55.54
- step: 67584
  fire_reward: 1827.08
  survival_pct: 94.54
  global_health: 55.1
- step: 68608
  fire_reward: 1699.07
  survival_pct: 94.0
  global_health: 56.45
- step: 69632
  fire_reward: 2139.85
  survival_pct: 96.11
  global_health: 56.71
- step: 70656
  fire_reward: 1988.2
  survival_pct: 94.79
  global_health: 54.89
- step: 71680
  fire_reward: 1799.55
  survival_pct: 93.75
  global_health: 54.99
- step: 72704
  fire_reward: 1732.89
  survival_pct: 94.22
  global_health: 55.98
- step: 73728
  fire_reward: 1998.88
  survival_pct: 95.33
  global_health: 56.32
- step: 74752
  fire_reward: 2139.74
  survival_pct: 96.08
  global_health: 56.12
- step: 75776
  fire_reward: 1948.23
  survival_pct: 95.56
  global_health: 56.6
- step: 76800
  fire_reward: 2031.01
  survival_pct: 95.0
  global_health: 55.2
- step: 77824
  fire_reward: 1707.83
  survival_pct: 93.92
  global_health: 55.17
- step: 78848
  fire_reward: 1955.92
  survival_pct: 95.24
  global_health: 55.42
- step: 79872
  fire_reward: 1836.06
  survival_pct: 94.48
  global_health: 55.07
- step: 80896
  fire_reward: 1742.92
  survival_pct: 94.22
  global_health: 56.39
- step: 81920
  fire_reward: 1858.11
  survival_pct: 93.98
  global_health: 54.33
- step: 82944
  fire_reward: 2014.0
  survival_pct: 95.21
  global_health: 54.67
- step: 83968
  fire_reward: 2095.92
  survival_pct: 96.15
  global_health: 56.59
- step: 84992
  fire_reward: 1924.02
  survival_pct: 94.39
  global_health: 54.48
- step: 86016
  fire_reward: 2032.58
  survival_pct: 95.88
  global_health: 55.54
- step: 87040
  fire_reward: 2030.16
  survival_pct: 95.88
  global_health: 55.67
- step: 88064
  fire_reward: 1920.17
  survival_pct: 94.9
  global_health: 55.18
- step: 89088
  fire_reward: 1976.15
  survival_pct: 95.53
  global_health: 55.74
- step: 90112
  fire_reward: 2086.53
  survival_pct: 95.9
  global_health: 56.44
- step: 91136
  fire_reward: 1930.2
  survival_pct: 95.4
  global_health: 55.88
- step: 92160
  fire_reward: 2085.28
  survival_pct: 96.47
  global_health: 56.5
- step: 93184
  fire_reward: 2138.62
  survival_pct: 96.76
  global_health: 57.49
- step: 94208
  fire_reward: 1611.98
  survival_pct: 93.17
  global_health: 54.11
- step: 95232
  fire_reward: 1921.07
  survival_pct: 94.9
  global_health: 55.24
- step: 96256
  fire_reward: 1783.08
  survival_pct: 94.17
  global_health: 54.86
- step: 97280
  fire_reward: 1820.48
  survival_pct: 94.05
  global_health: 54.55
- step: 98304
  fire_reward: 2148.08
  survival_pct: 95.83
  global_health: 56.8
- step: 99328
  fire_reward: 1571.11
  survival_pct: 91.98
  global_health: 55.04
- step: 100352
  fire_reward: 1750.41
  survival_pct: 94.72
  global_health: 55.87
- step: 101376
  fire_reward: 1996.73
  survival_pct: 95.51
  global_health: 55.73
- step: 102400
  fire_reward: 1890.48
  survival_pct: 95.17
  global_health: 55.88
- step: 103424
  fire_reward: 1953.93
  survival_pct: 95.73
  global_health: 56.06
- step: 104448
  fire_reward: 1857.11
  survival_pct: 94.79
  global_health: 56.17
- step: 105472
  fire_reward: 2191.38
  survival_pct: 96.67
  global_health: 55.8
- step: 106496
  fire_reward: 1851.22
  survival_pct: 94.81
  global_health: 55.75
- step: 107520
  fire_reward: 1989.5
  survival_pct: 95.09
  global_health: 55.32
- step: 108544
  fire_reward: 1849.4
  survival_pct: 94.88
  global_health: 55.56
- step: 109568
  fire_reward: 1945.52
  survival_pct: 95.83
  global_health: 56.31
- step: 110592
  fire_reward: 2026.28
  survival_pct: 95.46
  global_health: 55.51
- step: 111616
  fire_reward: 1742.66
  survival_pct: 94.61
  global_health: 55.75
- step: 112640
  fire_reward: 1792.55
  survival_pct: 94.9
  global_health: 56.43
- step: 113664
  fire_reward: 1955.26
  survival_pct: 95.89
  global_health: 56.63
- step: 114688
  fire_reward: 2160.45
  survival_pct: 96.47
  global_health: 56.2
- step: 115712
  fire_reward: 1932.34
  survival_pct: 94.63
  global_health: 54.08
- step: 116736
  fire_reward: 2096.72
  survival_pct: 96.33
  global_health: 55.89
- step: 117760
  fire_reward: 2211.54
  survival_pct: 97.29
  global_health: 57.35
- step: 118784
  fire_reward: 2144.25
  survival_pct: 96.27
  global_health: 56.68
- step: 119808
  fire_reward: 1725.86
  survival_pct: 93.61
  global_health: 54.24
- step: 120832
  fire_reward: 1969.98
  survival_pct: 95.74
  global_health: 56.21
- step: 121856
  fire_reward: 1886.28
  survival_pct: 95.65
  global_health: 56.85
- step: 122880
  fire_reward: 1907.07
  survival_pct: 94.58
  global_health: 56.19
- step: 123904
  fire_reward: 1836.21
  survival_pct: 95.71
  global_health: 56.47
- step: 124928
  fire_reward: 1902.6
  survival_pct: 95.44
  global_health: 56.22
- step: 125952
  fire_reward: 2260.09
  survival_pct: 96.86
  global_health: 55.96
- step: 126976
  fire_reward: 2102.24
  survival_pct: 95.65
  global_health: 55.1
- step: 128000
  fire_reward: 2155.74
  survival_pct: 96.67
  global_health: 57.23
- step: 129024
  fire_reward: 1717.55
  survival_pct: 93.89
  global_health: 55.06
- step: 130048
  fire_reward: 1909.07
  survival_pct: 94.89
  global_health: 54.47
- step: 131072
  fire_reward: 1977.97
  survival_pct: 95.21
  global_health: 55.95
- step: 132096
  fire_reward: 2049.25
  survival_pct: 95.18
  global_health: 54.96
- step: 133120
  fire_reward: 1690.31
  survival_pct: 94.02
  global_health: 54.69
- step: 134144
  fire_reward: 2028.81
  survival_pct: 95.31
  global_health: 55.71
- step: 135168
  fire_reward: 2085.95
  survival_pct: 96.11
  global_health: 56.75
- step: 136192
  fire_reward: 2005.83
  survival_pct: 95.49
  global_health: 56.27
- step: 137216
  fire_reward: 2014.74
  survival_pct: 95.21
  global_health: 55.73
- step: 138240
  fire_reward: 1799.43
  survival_pct: 94.27
  global_health: 55.62
- step: 139264
  fire_reward: 1878.21
  survival_pct: 94.72
  global_health: 54.84
- step: 140288
  fire_reward: 1898.7
  survival_pct: 94.69
  global_health: 55.38
- step: 141312
  fire_reward: 2025.48
  survival_pct: 95.75
  global_health: 56.16
- step: 142336
  fire_reward: 1993.93
  survival_pct: 94.78
  global_health: 54.41
- step: 143360
  fire_reward: 1883.19
  survival_pct: 95.52
  global_health: 55.29
- step: 144384
  fire_reward: 2180.18
  survival_pct: 96.15
  global_health: 55.56
- step: 145408
  fire_reward: 2070.88
  survival_pct: 95.74
  global_health: 54.98
- step: 146432
  fire_reward: 1778.18
  survival_pct: 93.78
  global_health: 54.37
- step: 147456
  fire_reward: 1645.29
  survival_pct: 93.82
  global_health: 54.88
- step: 148480
  fire_reward: 1934.0
  survival_pct: 95.49
  global_health: 56.54
- step: 149504
  fire_reward: 2032.28
  survival_pct: 96.46
  global_health: 56.82
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 119603
  window_end_step: 149504
  summaries: 30
  change: 4.507
  change_ci95:
  - -184.619
  - 193.632
  rise: 1980.643
commit: b79d422e44ab54433e1a219f60bbe5eefe8147fe
evaluated_at_commit: df8da9f142eefb17e7b685d0672ed817c2e332c7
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
  - rlr-o-clone
  fires:
  - fire-agent:vs-rlr-o-clone
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-rlr-o-clone
    n: 20
    survival_pct: 92.083
    survival_pct_sem: 1.12
    global_health: 52.178
    global_health_sem: 0.817
    fire_deaths: 0.75
    smoke_deaths: 4.0
    difficulty: 1920.82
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
    fire: fire-agent:vs-rlr-o-clone
    n: 20
    survival_pct: 94.167
    survival_pct_sem: 1.443
    global_health: 55.935
    global_health_sem: 0.943
    fire_deaths: 1.1
    smoke_deaths: 2.4
    difficulty: 1945.65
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
    fire: fire-agent:vs-rlr-o-clone
    n: 20
    survival_pct: 93.833
    survival_pct_sem: 1.451
    global_health: 56.59
    global_health_sem: 0.92
    fire_deaths: 1.1
    smoke_deaths: 2.6
    difficulty: 1927.291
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
  - strategy: rlr-o-clone
    fire: fire-agent:vs-rlr-o-clone
    n: 20
    survival_pct: 93.833
    survival_pct_sem: 1.28
    global_health: 56.04
    global_health_sem: 0.751
    fire_deaths: 1.25
    smoke_deaths: 2.45
    difficulty: 2027.476
  - strategy: rlr-o-clone
    fire: random
    n: 20
    survival_pct: 80.75
    survival_pct_sem: 4.359
    global_health: 48.876
    global_health_sem: 2.389
    fire_deaths: 6.55
    smoke_deaths: 5.0
    difficulty: 4387.478
shipped_at: '2026-12-24T13:56:14+00:00'
