format: firescape-fire-agent-card v1
name: vs-rlr-b
note: 'PPO on eq. 10 against the from-scratch rlr-b robots (RLR-B, stage 1) on the
  world after 0.2.0: 320,000 robot env steps, 54,866 fire decisions. Its reward rose
  from about -2,700 to about -1,000 to -500 by 100,000 env steps and wandered there;
  by the card''s plateau test it is not flat (the 95 % interval of the last fifth''s
  change, -258 to +179, is wider than 10 % of its rise, 178): its summaries are too
  noisy for the test to call a flat window flat at this length. Trained against RLR-B
  for the cross-play test (does an adversary trained against RLR-B hurt RLR-B more
  than ARLR-B?).'
trained_against: rlr-b
fire_agent:
  file: fire_agent.pt
  sha256: 63540ec49f5eb07c9227370c9345d33cbac5312499cf0464d549e537c943d196
  step: 320000
  decisions: 54866
  source: fa-rlr-b-s0/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-rlr-b-s0
  seed: 0
  env_steps: 320000
  decisions: 54866
  updates: 106
  wall_time_s: 5476.1
  config:
    against: rlr-b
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
    max_steps: 320000
    checkpoint_interval: 4096
    keep_checkpoints: 3
    summary_freq: 1024
    seed: 0
    torch_threads: 1
reward_curve:
- step: 1024
  fire_reward: -2677.23
  survival_pct: 65.4
  global_health: 39.43
- step: 2048
  fire_reward: -3059.77
  survival_pct: 63.33
  global_health: 38.81
- step: 3072
  fire_reward: -3723.16
  survival_pct: 59.52
  global_health: 37.77
- step: 4096
  fire_reward: -2366.42
  survival_pct: 68.17
  global_health: 41.53
- step: 5120
  fire_reward: -2428.8
  survival_pct: 68.11
  global_health: 42.4
- step: 6144
  fire_reward: -3504.73
  survival_pct: 59.63
  global_health: 36.89
- step: 7168
  fire_reward: -2191.81
  survival_pct: 68.33
  global_health: 41.6
- step: 8192
  fire_reward: -3246.91
  survival_pct: 61.94
  global_health: 38.25
- step: 9216
  fire_reward: -2421.85
  survival_pct: 67.59
  global_health: 41.29
- step: 10240
  fire_reward: -2495.93
  survival_pct: 67.33
  global_health: 41.29
- step: 11264
  fire_reward: -3062.88
  survival_pct: 62.78
  global_health: 38.01
- step: 12288
  fire_reward: -3329.5
  survival_pct: 62.5
  global_health: 39.86
- step: 13312
  fire_reward: -3353.35
  survival_pct: 61.47
  global_health: 37.53
- step: 14336
  fire_reward: -2262.31
  survival_pct: 68.49
  global_health: 41.28
- step: 15360
  fire_reward: -2484.17
  survival_pct: 67.59
  global_health: 40.94
- step: 16384
  fire_reward: -2940.81
  survival_pct: 63.42
  global_health: 37.25
- step: 17408
  fire_reward: -1692.14
  survival_pct: 72.02
  global_health: 44.01
- step: 18432
  fire_reward: -2005.88
  survival_pct: 70.17
  global_health: 41.73
- step: 19456
  fire_reward: -2540.83
  survival_pct: 66.19
  global_health: 40.13
- step: 20480
  fire_reward: -1787.27
  survival_pct: 70.83
  global_health: 42.02
- step: 21504
  fire_reward: -2172.35
  survival_pct: 69.42
  global_health: 42.76
- step: 22528
  fire_reward: -2417.11
  survival_pct: 67.04
  global_health: 40.67
- step: 23552
  fire_reward: -2525.88
  survival_pct: 66.96
  global_health: 40.82
- step: 24576
  fire_reward: -2457.76
  survival_pct: 66.05
  global_health: 39.61
- step: 25600
  fire_reward: -1836.32
  survival_pct: 70.63
  global_health: 42.03
- step: 26624
  fire_reward: -2184.03
  survival_pct: 67.95
  global_health: 39.98
- step: 27648
  fire_reward: -1650.13
  survival_pct: 72.22
  global_health: 42.01
- step: 28672
  fire_reward: -1859.1
  survival_pct: 71.02
  global_health: 42.04
- step: 29696
  fire_reward: -2853.55
  survival_pct: 64.48
  global_health: 37.99
- step: 30720
  fire_reward: -2263.52
  survival_pct: 68.24
  global_health: 41.47
- step: 31744
  fire_reward: -1685.73
  survival_pct: 71.08
  global_health: 41.54
- step: 32768
  fire_reward: -2684.34
  survival_pct: 65.35
  global_health: 40.36
- step: 33792
  fire_reward: -1270.83
  survival_pct: 74.56
  global_health: 44.18
- step: 34816
  fire_reward: -812.08
  survival_pct: 77.99
  global_health: 46.15
- step: 35840
  fire_reward: -1698.49
  survival_pct: 72.11
  global_health: 42.67
- step: 36864
  fire_reward: -1803.84
  survival_pct: 70.31
  global_health: 42.21
- step: 37888
  fire_reward: -1092.12
  survival_pct: 75.92
  global_health: 44.12
- step: 38912
  fire_reward: -749.08
  survival_pct: 77.46
  global_health: 45.85
- step: 39936
  fire_reward: -1200.96
  survival_pct: 75.0
  global_health: 44.18
- step: 40960
  fire_reward: -1554.62
  survival_pct: 72.55
  global_health: 42.2
- step: 41984
  fire_reward: -1133.59
  survival_pct: 74.91
  global_health: 44.51
- step: 43008
  fire_reward: -1171.76
  survival_pct: 75.78
  global_health: 44.63
- step: 44032
  fire_reward: -1606.58
  survival_pct: 71.67
  global_health: 42.36
- step: 45056
  fire_reward: -935.31
  survival_pct: 76.58
  global_health: 44.88
- step: 46080
  fire_reward: -1781.31
  survival_pct: 71.75
  global_health: 44.18
- step: 47104
  fire_reward: -1539.84
  survival_pct: 72.46
  global_health: 43.39
- step: 48128
  fire_reward: -1018.31
  survival_pct: 76.18
  global_health: 45.0
- step: 49152
  fire_reward: -1223.31
  survival_pct: 74.82
  global_health: 43.75
- step: 50176
  fire_reward: -1412.02
  survival_pct: 73.89
  global_health: 44.92
- step: 51200
  fire_reward: -1012.26
  survival_pct: 76.25
  global_health: 44.86
- step: 52224
  fire_reward: -880.43
  survival_pct: 77.5
  global_health: 45.4
- step: 53248
  fire_reward: -1470.25
  survival_pct: 73.15
  global_health: 43.44
- step: 54272
  fire_reward: -1822.77
  survival_pct: 70.56
  global_health: 41.79
- step: 55296
  fire_reward: -1597.22
  survival_pct: 72.78
  global_health: 43.06
- step: 56320
  fire_reward: -962.92
  survival_pct: 76.22
  global_health: 44.48
- step: 57344
  fire_reward: -1403.3
  survival_pct: 73.06
  global_health: 42.31
- step: 58368
  fire_reward: -1154.73
  survival_pct: 74.92
  global_health: 44.43
- step: 59392
  fire_reward: -675.71
  survival_pct: 77.65
  global_health: 44.6
- step: 60416
  fire_reward: -497.28
  survival_pct: 78.63
  global_health: 44.84
- step: 61440
  fire_reward: -480.41
  survival_pct: 78.98
  global_health: 45.48
- step: 62464
  fire_reward: -1007.07
  survival_pct: 75.2
  global_health: 42.84
- step: 63488
  fire_reward: -883.67
  survival_pct: 76.76
  global_health: 44.64
- step: 64512
  fire_reward: -910.88
  survival_pct: 76.59
  global_health: 44.12
- step: 65536
  fire_reward: -509.22
  survival_pct: 79.21
  global_health: 45.59
- step: 66560
  fire_reward: -956.92
  survival_pct: 75.83
  global_health: 43.85
- step: 67584
  fire_reward: -1028.55
  survival_pct: 75.78
  global_health: 45.56
- step: 68608
  fire_reward: -990.22
  survival_pct: 76.96
  global_health: 46.04
- step: 69632
  fire_reward: -1768.1
  survival_pct: 71.02
  global_health: 41.51
- step: 70656
  fire_reward: -1038.32
  survival_pct: 76.96
  global_health: 44.55
- step: 71680
  fire_reward: -654.02
  survival_pct: 78.61
  global_health: 46.45
- step: 72704
  fire_reward: -1744.16
  survival_pct: 71.25
  global_health: 41.31
- step: 73728
  fire_reward: -1068.63
  survival_pct: 76.15
  global_health: 46.1
- step: 74752
  fire_reward: -1091.2
  survival_pct: 75.56
  global_health: 43.31
- step: 75776
  fire_reward: -942.16
  survival_pct: 75.53
  global_health: 43.57
- step: 76800
  fire_reward: -1258.61
  survival_pct: 74.33
  global_health: 42.02
- step: 77824
  fire_reward: -983.6
  survival_pct: 76.27
  global_health: 45.3
- step: 78848
  fire_reward: -988.46
  survival_pct: 75.15
  global_health: 42.57
- step: 79872
  fire_reward: -990.55
  survival_pct: 76.32
  global_health: 45.06
- step: 80896
  fire_reward: -490.41
  survival_pct: 78.78
  global_health: 46.59
- step: 81920
  fire_reward: -756.77
  survival_pct: 77.31
  global_health: 44.49
- step: 82944
  fire_reward: -1029.18
  survival_pct: 75.42
  global_health: 43.68
- step: 83968
  fire_reward: -1055.6
  survival_pct: 75.29
  global_health: 43.48
- step: 84992
  fire_reward: -489.51
  survival_pct: 78.56
  global_health: 44.73
- step: 86016
  fire_reward: -1264.52
  survival_pct: 74.24
  global_health: 43.25
- step: 87040
  fire_reward: -1404.52
  survival_pct: 72.81
  global_health: 42.62
- step: 88064
  fire_reward: -1112.22
  survival_pct: 75.58
  global_health: 44.69
- step: 89088
  fire_reward: -1456.64
  survival_pct: 73.89
  global_health: 44.26
- step: 90112
  fire_reward: -585.65
  survival_pct: 78.6
  global_health: 45.3
- step: 91136
  fire_reward: -1141.96
  survival_pct: 74.08
  global_health: 42.73
- step: 92160
  fire_reward: -611.36
  survival_pct: 78.17
  global_health: 45.41
- step: 93184
  fire_reward: -1281.13
  survival_pct: 74.37
  global_health: 43.06
- step: 94208
  fire_reward: -1162.91
  survival_pct: 75.0
  global_health: 43.41
- step: 95232
  fire_reward: -991.32
  survival_pct: 75.53
  global_health: 43.35
- step: 96256
  fire_reward: -658.52
  survival_pct: 78.24
  global_health: 45.09
- step: 97280
  fire_reward: -678.4
  survival_pct: 78.25
  global_health: 45.89
- step: 98304
  fire_reward: -913.67
  survival_pct: 76.52
  global_health: 43.99
- step: 99328
  fire_reward: -678.41
  survival_pct: 77.02
  global_health: 44.16
- step: 100352
  fire_reward: -883.39
  survival_pct: 77.02
  global_health: 45.78
- step: 101376
  fire_reward: -728.43
  survival_pct: 77.06
  global_health: 45.03
- step: 102400
  fire_reward: -539.35
  survival_pct: 79.07
  global_health: 45.83
- step: 103424
  fire_reward: -940.38
  survival_pct: 76.22
  global_health: 43.22
- step: 104448
  fire_reward: -663.74
  survival_pct: 77.73
  global_health: 46.12
- step: 105472
  fire_reward: -964.51
  survival_pct: 76.56
  global_health: 43.53
- step: 106496
  fire_reward: -858.84
  survival_pct: 76.58
  global_health: 44.71
- step: 107520
  fire_reward: -1078.07
  survival_pct: 75.39
  global_health: 44.01
- step: 108544
  fire_reward: -965.89
  survival_pct: 75.73
  global_health: 44.32
- step: 109568
  fire_reward: -418.62
  survival_pct: 79.31
  global_health: 44.94
- step: 110592
  fire_reward: -376.99
  survival_pct: 79.17
  global_health: 44.59
- step: 111616
  fire_reward: -420.8
  survival_pct: 80.0
  global_health: 46.43
- step: 112640
  fire_reward: -1345.56
  survival_pct: 74.17
  global_health: 43.74
- step: 113664
  fire_reward: -1177.32
  survival_pct: 74.74
  global_health: 44.34
- step: 114688
  fire_reward: -1088.7
  survival_pct: 74.83
  global_health: 43.03
- step: 115712
  fire_reward: -631.13
  survival_pct: 77.88
  global_health: 44.85
- step: 116736
  fire_reward: -726.23
  survival_pct: 77.35
  global_health: 44.79
- step: 117760
  fire_reward: -487.9
  survival_pct: 78.71
  global_health: 44.94
- step: 118784
  fire_reward: -946.92
  survival_pct: 76.45
  global_health: 44.63
- step: 119808
  fire_reward: -908.51
  survival_pct: 76.88
  global_health: 45.3
- step: 120832
  fire_reward: -895.12
  survival_pct: 76.93
  global_health: 45.67
- step: 121856
  fire_reward: -1408.97
  survival_pct: 73.56
  global_health: 44.29
- step: 122880
  fire_reward: -1486.05
  survival_pct: 73.54
  global_health: 43.79
- step: 123904
  fire_reward: -839.82
  survival_pct: 77.06
  global_health: 44.76
- step: 124928
  fire_reward: -847.44
  survival_pct: 77.14
  global_health: 44.22
- step: 125952
  fire_reward: -1116.85
  survival_pct: 75.24
  global_health: 43.68
- step: 126976
  fire_reward: -899.44
  survival_pct: 76.51
  global_health: 44.82
- step: 128000
  fire_reward: -1095.93
  survival_pct: 75.25
  global_health: 44.49
- step: 129024
  fire_reward: -978.75
  survival_pct: 76.33
  global_health: 44.28
- step: 130048
  fire_reward: -874.45
  survival_pct: 76.67
  global_health: 44.98
- step: 131072
  fire_reward: -766.99
  survival_pct: 77.62
  global_health: 45.09
- step: 132096
  fire_reward: -1157.7
  survival_pct: 75.23
  global_health: 43.93
- step: 133120
  fire_reward: -1203.15
  survival_pct: 75.33
  global_health: 45.36
- step: 134144
  fire_reward: -783.93
  survival_pct: 77.46
  global_health: 44.06
- step: 135168
  fire_reward: -740.11
  survival_pct: 77.54
  global_health: 45.01
- step: 136192
  fire_reward: -988.78
  survival_pct: 75.96
  global_health: 42.28
- step: 137216
  fire_reward: -732.56
  survival_pct: 76.92
  global_health: 43.58
- step: 138240
  fire_reward: -1273.8
  survival_pct: 74.56
  global_health: 43.69
- step: 139264
  fire_reward: -604.23
  survival_pct: 78.33
  global_health: 45.74
- step: 140288
  fire_reward: -800.91
  survival_pct: 76.52
  global_health: 44.41
- step: 141312
  fire_reward: -812.99
  survival_pct: 76.98
  global_health: 44.85
- step: 142336
  fire_reward: -1029.75
  survival_pct: 75.69
  global_health: 43.93
- step: 143360
  fire_reward: -835.11
  survival_pct: 77.5
  global_health: 44.73
- step: 144384
  fire_reward: -887.1
  survival_pct: 76.51
  global_health: 44.0
- step: 145408
  fire_reward: -1069.97
  survival_pct: 75.5
  global_health: 43.4
- step: 146432
  fire_reward: -1025.51
  survival_pct: 75.8
  global_health: 44.27
- step: 147456
  fire_reward: -503.61
  survival_pct: 78.89
  global_health: 45.57
- step: 148480
  fire_reward: -925.95
  survival_pct: 77.04
  global_health: 45.55
- step: 149504
  fire_reward: -773.58
  survival_pct: 77.2
  global_health: 43.89
- step: 150528
  fire_reward: -479.38
  survival_pct: 79.0
  global_health: 46.16
- step: 151552
  fire_reward: -1526.64
  survival_pct: 72.96
  global_health: 44.26
- step: 152576
  fire_reward: -1272.2
  survival_pct: 74.3
  global_health: 43.42
- step: 153600
  fire_reward: -966.23
  survival_pct: 76.19
  global_health: 45.05
- step: 154624
  fire_reward: -1000.01
  survival_pct: 76.3
  global_health: 44.65
- step: 155648
  fire_reward: -1437.85
  survival_pct: 73.16
  global_health: 42.98
- step: 156672
  fire_reward: -677.63
  survival_pct: 78.17
  global_health: 45.53
- step: 157696
  fire_reward: -380.49
  survival_pct: 79.93
  global_health: 45.65
- step: 158720
  fire_reward: -721.18
  survival_pct: 77.5
  global_health: 45.23
- step: 159744
  fire_reward: -933.01
  survival_pct: 76.52
  global_health: 44.68
- step: 160768
  fire_reward: -1121.7
  survival_pct: 75.0
  global_health: 43.49
- step: 161792
  fire_reward: -944.14
  survival_pct: 76.06
  global_health: 44.25
- step: 162816
  fire_reward: -931.42
  survival_pct: 76.83
  global_health: 45.9
- step: 163840
  fire_reward: -1277.11
  survival_pct: 74.02
  global_health: 42.76
- step: 164864
  fire_reward: -985.93
  survival_pct: 75.4
  global_health: 43.86
- step: 165888
  fire_reward: -1231.05
  survival_pct: 74.67
  global_health: 43.77
- step: 166912
  fire_reward: -1029.17
  survival_pct: 75.61
  global_health: 44.41
- step: 167936
  fire_reward: -1189.52
  survival_pct: 75.21
  global_health: 44.85
- step: 168960
  fire_reward: -1178.12
  survival_pct: 74.91
  global_health: 43.95
- step: 169984
  fire_reward: -1315.06
  survival_pct: 74.77
  global_health: 44.01
- step: 171008
  fire_reward: -812.85
  survival_pct: 77.8
  global_health: 45.71
- step: 172032
  fire_reward: -923.92
  survival_pct: 77.08
  global_health: 44.66
- step: 173056
  fire_reward: -926.61
  survival_pct: 76.52
  global_health: 44.85
- step: 174080
  fire_reward: -926.1
  survival_pct: 76.14
  global_health: 43.63
- step: 175104
  fire_reward: -1062.25
  survival_pct: 75.56
  global_health: 44.3
- step: 176128
  fire_reward: -1170.2
  survival_pct: 75.68
  global_health: 45.05
- step: 177152
  fire_reward: -879.77
  survival_pct: 76.35
  global_health: 44.06
- step: 178176
  fire_reward: -1092.15
  survival_pct: 75.28
  global_health: 45.07
- step: 179200
  fire_reward: -942.36
  survival_pct: 76.06
  global_health: 44.26
- step: 180224
  fire_reward: -824.38
  survival_pct: 76.51
  global_health: 43.98
- step: 181248
  fire_reward: -648.99
  survival_pct: 77.8
  global_health: 44.62
- step: 182272
  fire_reward: -940.18
  survival_pct: 76.43
  global_health: 45.23
- step: 183296
  fire_reward: -1180.02
  survival_pct: 74.82
  global_health: 43.59
- step: 184320
  fire_reward: -1216.79
  survival_pct: 74.84
  global_health: 44.15
- step: 185344
  fire_reward: -830.12
  survival_pct: 76.93
  global_health: 44.09
- step: 186368
  fire_reward: -1384.29
  survival_pct: 73.43
  global_health: 43.93
- step: 187392
  fire_reward: -977.31
  survival_pct: 76.67
  global_health: 44.61
- step: 188416
  fire_reward: -1279.9
  survival_pct: 74.13
  global_health: 43.88
- step: 189440
  fire_reward: -915.62
  survival_pct: 77.02
  global_health: 44.47
- step: 190464
  fire_reward: -887.08
  survival_pct: 76.09
  global_health: 43.16
- step: 191488
  fire_reward: -543.2
  survival_pct: 78.81
  global_health: 44.12
- step: 192512
  fire_reward: -1180.4
  survival_pct: 75.0
  global_health: 43.86
- step: 193536
  fire_reward: -1189.04
  survival_pct: 75.0
  global_health: 43.53
- step: 194560
  fire_reward: -874.77
  survival_pct: 76.74
  global_health: 44.68
- step: 195584
  fire_reward: -1096.33
  survival_pct: 76.37
  global_health: 44.96
- step: 196608
  fire_reward: -929.53
  survival_pct: 76.6
  global_health: 44.01
- step: 197632
  fire_reward: -1288.69
  survival_pct: 73.95
  global_health: 42.85
- step: 198656
  fire_reward: -641.2
  survival_pct: 78.48
  global_health: 44.95
- step: 199680
  fire_reward: -1301.11
  survival_pct: 74.42
  global_health: 44.4
- step: 200704
  fire_reward: -634.33
  survival_pct: 78.08
  global_health: 45.6
- step: 201728
  fire_reward: -1293.2
  survival_pct: 74.61
  global_health: 44.7
- step: 202752
  fire_reward: -1032.87
  survival_pct: 75.63
  global_health: 43.34
- step: 203776
  fire_reward: -1014.85
  survival_pct: 75.3
  global_health: 43.88
- step: 204800
  fire_reward: -663.68
  survival_pct: 78.49
  global_health: 44.7
- step: 205824
  fire_reward: -543.21
  survival_pct: 77.81
  global_health: 44.19
- step: 206848
  fire_reward: -921.68
  survival_pct: 76.25
  global_health: 45.29
- step: 207872
  fire_reward: -584.54
  survival_pct: 78.54
  global_health: 45.26
- step: 208896
  fire_reward: -752.83
  survival_pct: 77.6
  global_health: 44.55
- step: 209920
  fire_reward: -871.96
  survival_pct: 76.75
  global_health: 45.12
- step: 210944
  fire_reward: -1146.14
  survival_pct: 75.35
  global_health: 44.04
- step: 211968
  fire_reward: -935.13
  survival_pct: 76.32
  global_health: 44.3
- step: 212992
  fire_reward: -914.43
  survival_pct: 76.82
  global_health: 44.85
- step: 214016
  fire_reward: -980.79
  survival_pct: 75.6
  global_health: 45.35
- step: 215040
  fire_reward: -1054.69
  survival_pct: 76.28
  global_health: 45.3
- step: 216064
  fire_reward: -1174.87
  survival_pct: 74.55
  global_health: 43.92
- step: 217088
  fire_reward: -882.77
  survival_pct: 76.48
  global_health: 43.82
- step: 218112
  fire_reward: -781.29
  survival_pct: 77.39
  global_health: 45.36
- step: 219136
  fire_reward: -653.97
  survival_pct: 77.72
  global_health: 44.68
- step: 220160
  fire_reward: -724.09
  survival_pct: 78.06
  global_health: 45.85
- step: 221184
  fire_reward: -953.45
  survival_pct: 76.16
  global_health: 44.28
- step: 222208
  fire_reward: -999.42
  survival_pct: 76.11
  global_health: 44.85
- step: 223232
  fire_reward: -1056.38
  survival_pct: 75.16
  global_health: 43.35
- step: 224256
  fire_reward: -690.97
  survival_pct: 77.75
  global_health: 45.06
- step: 225280
  fire_reward: -647.26
  survival_pct: 78.41
  global_health: 45.48
- step: 226304
  fire_reward: -1393.77
  survival_pct: 73.7
  global_health: 42.91
- step: 227328
  fire_reward: -1629.95
  survival_pct: 72.11
  global_health: 43.18
- step: 228352
  fire_reward: -281.8
  survival_pct: 80.32
  global_health: 46.18
- step: 229376
  fire_reward: -650.8
  survival_pct: 78.12
  global_health: 44.1
- step: 230400
  fire_reward: -1083.01
  survival_pct: 76.11
  global_health: 44.69
- step: 231424
  fire_reward: -914.62
  survival_pct: 76.21
  global_health: 44.08
- step: 232448
  fire_reward: -941.65
  survival_pct: 75.67
  global_health: 44.03
- step: 233472
  fire_reward: -740.43
  survival_pct: 76.83
  global_health: 43.68
- step: 234496
  fire_reward: -1154.56
  survival_pct: 74.83
  global_health: 43.15
- step: 235520
  fire_reward: -1034.33
  survival_pct: 75.97
  global_health: 44.26
- step: 236544
  fire_reward: -1256.88
  survival_pct: 73.94
  global_health: 43.99
- step: 237568
  fire_reward: -1542.7
  survival_pct: 72.4
  global_health: 42.35
- step: 238592
  fire_reward: -914.71
  survival_pct: 77.46
  global_health: 44.64
- step: 239616
  fire_reward: -1296.49
  survival_pct: 74.85
  global_health: 44.22
- step: 240640
  fire_reward: -924.47
  survival_pct: 76.25
  global_health: 44.35
- step: 241664
  fire_reward: -579.88
  survival_pct: 78.08
  global_health: 44.16
- step: 242688
  fire_reward: -886.98
  survival_pct: 76.4
  global_health: 44.17
- step: 243712
  fire_reward: -890.22
  survival_pct: 77.08
  global_health: 44.74
- step: 244736
  fire_reward: -796.19
  survival_pct: 77.6
  global_health: 44.88
- step: 245760
  fire_reward: -1036.31
  survival_pct: 75.43
  global_health: 44.0
- step: 246784
  fire_reward: -490.58
  survival_pct: 79.68
  global_health: 46.38
- step: 247808
  fire_reward: -850.01
  survival_pct: 77.17
  global_health: 45.4
- step: 248832
  fire_reward: -1335.64
  survival_pct: 74.49
  global_health: 42.39
- step: 249856
  fire_reward: -1230.18
  survival_pct: 74.21
  global_health: 43.21
- step: 250880
  fire_reward: -1002.59
  survival_pct: 75.87
  global_health: 43.86
- step: 251904
  fire_reward: -542.33
  survival_pct: 78.92
  global_health: 45.82
- step: 252928
  fire_reward: -1067.12
  survival_pct: 75.97
  global_health: 44.8
- step: 253952
  fire_reward: -647.4
  survival_pct: 77.78
  global_health: 44.01
- step: 254976
  fire_reward: -637.18
  survival_pct: 78.48
  global_health: 44.82
- step: 256000
  fire_reward: -701.98
  survival_pct: 77.54
  global_health: 45.14
- step: 257024
  fire_reward: -770.3
  survival_pct: 77.54
  global_health: 45.06
- step: 258048
  fire_reward: -932.71
  survival_pct: 76.48
  global_health: 44.43
- step: 259072
  fire_reward: -420.1
  survival_pct: 78.71
  global_health: 45.22
- step: 260096
  fire_reward: -1004.72
  survival_pct: 75.94
  global_health: 45.26
- step: 261120
  fire_reward: -809.54
  survival_pct: 77.46
  global_health: 45.15
- step: 262144
  fire_reward: -786.21
  survival_pct: 77.03
  global_health: 44.85
- step: 263168
  fire_reward: -746.67
  survival_pct: 77.32
  global_health: 43.95
- step: 264192
  fire_reward: -1173.42
  survival_pct: 75.0
  global_health: 43.16
- step: 265216
  fire_reward: -660.13
  survival_pct: 78.12
  global_health: 45.21
- step: 266240
  fire_reward: -724.86
  survival_pct: 77.01
  global_health: 43.45
- step: 267264
  fire_reward: -1593.88
  survival_pct: 72.12
  global_health: 42.3
- step: 268288
  fire_reward: -745.79
  survival_pct: 77.46
  global_health: 44.08
- step: 269312
  fire_reward: -733.57
  survival_pct: 77.58
  global_health: 45.02
- step: 270336
  fire_reward: -871.91
  survival_pct: 76.53
  global_health: 44.36
- step: 271360
  fire_reward: -1014.6
  survival_pct: 76.11
  global_health: 44.34
- step: 272384
  fire_reward: -705.07
  survival_pct: 77.4
  global_health: 43.97
- step: 273408
  fire_reward: -1121.0
  survival_pct: 75.78
  global_health: 43.9
- step: 274432
  fire_reward: -820.18
  survival_pct: 77.11
  global_health: 45.21
- step: 275456
  fire_reward: -429.46
  survival_pct: 79.37
  global_health: 45.89
- step: 276480
  fire_reward: -437.33
  survival_pct: 78.78
  global_health: 44.46
- step: 277504
  fire_reward: -1202.16
  survival_pct: 75.51
  global_health: 43.63
- step: 278528
  fire_reward: -829.99
  survival_pct: 77.03
  global_health: 45.03
- step: 279552
  fire_reward: -904.85
  survival_pct: 76.81
  global_health: 44.62
- step: 280576
  fire_reward: -1134.98
  survival_pct: 74.65
  global_health: 42.55
- step: 281600
  fire_reward: -815.68
  survival_pct: 76.8
  global_health: 43.83
- step: 282624
  fire_reward: -1189.01
  survival_pct: 74.7
  global_health: 42.95
- step: 283648
  fire_reward: -1541.79
  survival_pct: 73.1
  global_health: 42.35
- step: 284672
  fire_reward: -905.81
  survival_pct: 76.0
  global_health: 43.94
- step: 285696
  fire_reward: -1201.11
  survival_pct: 75.07
  global_health: 44.56
- step: 286720
  fire_reward: -967.78
  survival_pct: 75.9
  global_health: 43.44
- step: 287744
  fire_reward: -763.81
  survival_pct: 77.65
  global_health: 45.26
- step: 288768
  fire_reward: -845.18
  survival_pct: 76.67
  global_health: 44.08
- step: 289792
  fire_reward: -990.71
  survival_pct: 76.58
  global_health: 43.57
- step: 290816
  fire_reward: -1245.43
  survival_pct: 74.2
  global_health: 43.56
- step: 291840
  fire_reward: -766.3
  survival_pct: 77.37
  global_health: 43.22
- step: 292864
  fire_reward: -1029.82
  survival_pct: 76.67
  global_health: 44.94
- step: 293888
  fire_reward: -1140.89
  survival_pct: 74.64
  global_health: 43.57
- step: 294912
  fire_reward: -966.26
  survival_pct: 76.2
  global_health: 44.64
- step: 295936
  fire_reward: -1427.53
  survival_pct: 73.67
  global_health: 44.3
- step: 296960
  fire_reward: -1130.23
  survival_pct: 75.49
  global_health: 43.89
- step: 297984
  fire_reward: -371.25
  survival_pct: 79.72
  global_health: 46.22
- step: 299008
  fire_reward: -766.77
  survival_pct: 77.46
  global_health: 45.71
- step: 300032
  fire_reward: -668.5
  survival_pct: 78.19
  global_health: 45.13
- step: 301056
  fire_reward: -653.86
  survival_pct: 78.48
  global_health: 45.9
- step: 302080
  fire_reward: -1159.07
  survival_pct: 74.6
  global_health: 43.98
- step: 303104
  fire_reward: -945.25
  survival_pct: 75.87
  global_health: 44.43
- step: 304128
  fire_reward: -929.18
  survival_pct: 76.47
  global_health: 43.43
- step: 305152
  fire_reward: -1057.52
  survival_pct: 76.05
  global_health: 44.39
- step: 306176
  fire_reward: -588.57
  survival_pct: 78.08
  global_health: 44.06
- step: 307200
  fire_reward: -913.07
  survival_pct: 77.2
  global_health: 44.65
- step: 308224
  fire_reward: -1027.4
  survival_pct: 75.89
  global_health: 44.38
- step: 309248
  fire_reward: -420.57
  survival_pct: 79.26
  global_health: 45.64
- step: 310272
  fire_reward: -892.59
  survival_pct: 77.05
  global_health: 44.84
- step: 311296
  fire_reward: -1047.54
  survival_pct: 75.21
  global_health: 43.4
- step: 312320
  fire_reward: -1068.98
  survival_pct: 75.78
  global_health: 44.21
- step: 313344
  fire_reward: -880.88
  survival_pct: 76.89
  global_health: 44.97
- step: 314368
  fire_reward: -721.87
  survival_pct: 77.68
  global_health: 45.17
- step: 315392
  fire_reward: -1177.91
  survival_pct: 74.86
  global_health: 43.63
- step: 316416
  fire_reward: -787.85
  survival_pct: 77.42
  global_health: 44.57
- step: 317440
  fire_reward: -921.18
  survival_pct: 76.88
  global_health: 44.96
- step: 318464
  fire_reward: -1032.62
  survival_pct: 75.35
  global_health: 44.23
- step: 319488
  fire_reward: -453.26
  survival_pct: 79.05
  global_health: 44.92
- step: 320000
  fire_reward: -901.21
  survival_pct: 76.67
  global_health: 43.91
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: false
  window_start_step: 256000
  window_end_step: 320000
  summaries: 64
  change: -39.859
  change_ci95:
  - -258.444
  - 178.726
  rise: 1777.392
commit: f18e27ce1ceb805a4963e71059c21fd582340092
evaluated_at_commit: 7b2d7f99319928bfcda554987883a0b7d9cbc996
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
  - rlr-b
  fires:
  - fire-agent:vs-rlr-b
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-rlr-b
    n: 20
    survival_pct: 90.083
    survival_pct_sem: 1.669
    global_health: 51.675
    global_health_sem: 0.984
    fire_deaths: 1.35
    smoke_deaths: 4.6
    difficulty: 2079.805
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
    fire: fire-agent:vs-rlr-b
    n: 20
    survival_pct: 93.75
    survival_pct_sem: 1.622
    global_health: 55.833
    global_health_sem: 1.038
    fire_deaths: 1.3
    smoke_deaths: 2.45
    difficulty: 2111.95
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
    fire: fire-agent:vs-rlr-b
    n: 20
    survival_pct: 93.833
    survival_pct_sem: 1.496
    global_health: 56.658
    global_health_sem: 0.899
    fire_deaths: 1.25
    smoke_deaths: 2.45
    difficulty: 2119.09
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
  - strategy: rlr-b
    fire: fire-agent:vs-rlr-b
    n: 20
    survival_pct: 74.333
    survival_pct_sem: 1.686
    global_health: 45.217
    global_health_sem: 0.926
    fire_deaths: 5.25
    smoke_deaths: 10.15
    difficulty: 2161.674
  - strategy: rlr-b
    fire: random
    n: 20
    survival_pct: 62.667
    survival_pct_sem: 3.745
    global_health: 38.772
    global_health_sem: 2.029
    fire_deaths: 10.25
    smoke_deaths: 12.15
    difficulty: 4568.23
shipped_at: '2026-12-24T12:32:41+00:00'
