format: firescape-fire-agent-card v1
name: vs-rlr-b
note: 'PPO on eq. 10 against the from-scratch rlr-b robots (RLR-B, stage 1) on the
  world after 0.2.0: 1,600,000 robot env steps. Trained to 320,000 (run fa-rlr-b-s0,
  main f18e27c), not flat there (-40, 95 % -258 to +179, bound 178): its summaries
  scatter by about +-300, so the test needs a long window. Trained on in a copy (run
  fa-rlr-b-s0-long): resumed with --max-steps 700000 (to 352,800), then with --max-steps
  1600000 --no-until-flat (main a31544d; the learning code as at f18e27c), each resume
  raising the learning rate again. From 612,352 on the change over the last fifth
  stayed within -154 to +146 (bound 171-183, under 9 % of the rise) and the verdict
  flickered at its bound (flat at 552 of those 966 summaries; a small upward drift
  of about +60 to +100 from 1.3M to 1.53M); it was flat at each of the last 66 summaries,
  1,533,952 to the cap of 1,600,000, where the learning rate reached zero (change
  -66 to +78). The 320,000-step agent plays as fire-agent:runs/fire/fa-rlr-b-s0.'
trained_against: rlr-b
fire_agent:
  file: fire_agent.pt
  sha256: 383bc80cef4a1a418099c6ab91521b39d4672e748e81591881c86c8441726a91
  step: 1600000
  decisions: 301648
  source: fa-rlr-b-s0-long/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-rlr-b-s0-long
  seed: 0
  env_steps: 1600000
  decisions: 301648
  updates: 583
  wall_time_s: 11142.6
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
    max_steps: 1600000
    stop: max_steps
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
- step: 320512
  fire_reward: -1909.12
  survival_pct: 70.56
  global_health: 41.69
- step: 321536
  fire_reward: -434.1
  survival_pct: 79.78
  global_health: 45.3
- step: 322560
  fire_reward: -950.39
  survival_pct: 76.14
  global_health: 43.13
- step: 323584
  fire_reward: -333.75
  survival_pct: 79.72
  global_health: 45.27
- step: 324608
  fire_reward: -872.74
  survival_pct: 75.93
  global_health: 43.9
- step: 325632
  fire_reward: -400.51
  survival_pct: 80.08
  global_health: 47.21
- step: 326656
  fire_reward: -1368.59
  survival_pct: 72.92
  global_health: 42.03
- step: 327680
  fire_reward: -1155.58
  survival_pct: 75.68
  global_health: 45.36
- step: 328704
  fire_reward: -1089.87
  survival_pct: 75.79
  global_health: 44.61
- step: 329728
  fire_reward: -1352.93
  survival_pct: 74.07
  global_health: 43.46
- step: 330752
  fire_reward: -993.7
  survival_pct: 75.94
  global_health: 43.92
- step: 331776
  fire_reward: -892.41
  survival_pct: 76.41
  global_health: 43.49
- step: 332800
  fire_reward: -1131.47
  survival_pct: 75.45
  global_health: 45.02
- step: 333824
  fire_reward: -834.02
  survival_pct: 76.67
  global_health: 45.23
- step: 334848
  fire_reward: -741.0
  survival_pct: 78.14
  global_health: 45.65
- step: 335872
  fire_reward: -600.18
  survival_pct: 77.83
  global_health: 44.6
- step: 336896
  fire_reward: -859.54
  survival_pct: 76.67
  global_health: 44.45
- step: 337920
  fire_reward: -652.61
  survival_pct: 77.88
  global_health: 43.96
- step: 338944
  fire_reward: -1082.89
  survival_pct: 76.53
  global_health: 45.55
- step: 339968
  fire_reward: -896.86
  survival_pct: 76.96
  global_health: 44.9
- step: 340992
  fire_reward: -1165.54
  survival_pct: 74.65
  global_health: 43.99
- step: 342016
  fire_reward: -1159.34
  survival_pct: 74.02
  global_health: 41.88
- step: 343040
  fire_reward: -665.37
  survival_pct: 78.89
  global_health: 44.98
- step: 344064
  fire_reward: -1226.68
  survival_pct: 74.28
  global_health: 43.23
- step: 345088
  fire_reward: -988.11
  survival_pct: 76.14
  global_health: 43.75
- step: 346112
  fire_reward: -933.44
  survival_pct: 76.41
  global_health: 43.67
- step: 347136
  fire_reward: -1287.48
  survival_pct: 74.6
  global_health: 43.96
- step: 348160
  fire_reward: -907.6
  survival_pct: 76.88
  global_health: 44.25
- step: 349184
  fire_reward: -1245.65
  survival_pct: 74.65
  global_health: 43.4
- step: 350208
  fire_reward: -1244.13
  survival_pct: 74.25
  global_health: 43.29
- step: 351232
  fire_reward: -483.09
  survival_pct: 79.7
  global_health: 45.77
- step: 352256
  fire_reward: -948.11
  survival_pct: 76.79
  global_health: 45.0
- step: 353280
  fire_reward: -1103.44
  survival_pct: 74.76
  global_health: 44.08
- step: 354304
  fire_reward: -817.46
  survival_pct: 77.25
  global_health: 45.14
- step: 355328
  fire_reward: -710.36
  survival_pct: 78.27
  global_health: 45.06
- step: 356352
  fire_reward: -1129.73
  survival_pct: 75.75
  global_health: 45.05
- step: 357376
  fire_reward: -1177.81
  survival_pct: 74.75
  global_health: 42.86
- step: 358400
  fire_reward: -723.11
  survival_pct: 77.83
  global_health: 45.06
- step: 359424
  fire_reward: -993.46
  survival_pct: 76.67
  global_health: 44.3
- step: 360448
  fire_reward: -676.76
  survival_pct: 78.4
  global_health: 45.54
- step: 361472
  fire_reward: -623.25
  survival_pct: 78.65
  global_health: 45.48
- step: 362496
  fire_reward: -1155.0
  survival_pct: 74.87
  global_health: 43.58
- step: 363520
  fire_reward: -1145.32
  survival_pct: 74.77
  global_health: 43.18
- step: 364544
  fire_reward: -725.38
  survival_pct: 78.25
  global_health: 45.12
- step: 365568
  fire_reward: -1313.95
  survival_pct: 73.52
  global_health: 42.91
- step: 366592
  fire_reward: -646.35
  survival_pct: 78.6
  global_health: 44.96
- step: 367616
  fire_reward: -1044.56
  survival_pct: 76.59
  global_health: 44.3
- step: 368640
  fire_reward: -1192.78
  survival_pct: 75.0
  global_health: 44.51
- step: 369664
  fire_reward: -871.07
  survival_pct: 77.05
  global_health: 43.85
- step: 370688
  fire_reward: -1089.86
  survival_pct: 75.42
  global_health: 44.76
- step: 371712
  fire_reward: -1080.05
  survival_pct: 75.0
  global_health: 42.72
- step: 372736
  fire_reward: -752.23
  survival_pct: 77.87
  global_health: 44.69
- step: 373760
  fire_reward: -1404.12
  survival_pct: 73.97
  global_health: 43.78
- step: 374784
  fire_reward: -685.82
  survival_pct: 77.5
  global_health: 44.68
- step: 375808
  fire_reward: -926.93
  survival_pct: 75.87
  global_health: 42.58
- step: 376832
  fire_reward: -934.47
  survival_pct: 75.8
  global_health: 43.9
- step: 377856
  fire_reward: -881.34
  survival_pct: 76.81
  global_health: 43.74
- step: 378880
  fire_reward: -734.31
  survival_pct: 77.33
  global_health: 43.66
- step: 379904
  fire_reward: -1316.45
  survival_pct: 74.42
  global_health: 44.41
- step: 380928
  fire_reward: -1038.93
  survival_pct: 75.98
  global_health: 43.81
- step: 381952
  fire_reward: -1109.92
  survival_pct: 75.61
  global_health: 44.02
- step: 382976
  fire_reward: -1134.01
  survival_pct: 75.91
  global_health: 45.19
- step: 384000
  fire_reward: -1202.41
  survival_pct: 74.75
  global_health: 43.33
- step: 385024
  fire_reward: -948.0
  survival_pct: 76.35
  global_health: 45.2
- step: 386048
  fire_reward: -970.51
  survival_pct: 75.79
  global_health: 43.66
- step: 387072
  fire_reward: -1102.4
  survival_pct: 75.28
  global_health: 43.69
- step: 388096
  fire_reward: -519.51
  survival_pct: 78.48
  global_health: 45.54
- step: 389120
  fire_reward: -817.23
  survival_pct: 77.5
  global_health: 44.16
- step: 390144
  fire_reward: -1327.28
  survival_pct: 74.6
  global_health: 43.93
- step: 391168
  fire_reward: -943.21
  survival_pct: 76.38
  global_health: 45.03
- step: 392192
  fire_reward: -1249.86
  survival_pct: 74.85
  global_health: 42.94
- step: 393216
  fire_reward: -916.88
  survival_pct: 76.6
  global_health: 45.04
- step: 394240
  fire_reward: -1040.12
  survival_pct: 76.13
  global_health: 45.18
- step: 395264
  fire_reward: -917.04
  survival_pct: 76.42
  global_health: 44.01
- step: 396288
  fire_reward: -542.35
  survival_pct: 78.91
  global_health: 44.59
- step: 397312
  fire_reward: -1350.72
  survival_pct: 73.7
  global_health: 43.89
- step: 398336
  fire_reward: -886.8
  survival_pct: 76.67
  global_health: 44.37
- step: 399360
  fire_reward: -1240.71
  survival_pct: 74.75
  global_health: 43.62
- step: 400384
  fire_reward: -855.99
  survival_pct: 77.46
  global_health: 45.22
- step: 401408
  fire_reward: -668.52
  survival_pct: 78.55
  global_health: 45.06
- step: 402432
  fire_reward: -982.74
  survival_pct: 76.03
  global_health: 43.64
- step: 403456
  fire_reward: -593.01
  survival_pct: 78.96
  global_health: 46.66
- step: 404480
  fire_reward: -1058.51
  survival_pct: 76.43
  global_health: 44.62
- step: 405504
  fire_reward: -519.52
  survival_pct: 78.41
  global_health: 44.45
- step: 406528
  fire_reward: -989.29
  survival_pct: 75.88
  global_health: 44.0
- step: 407552
  fire_reward: -818.84
  survival_pct: 77.13
  global_health: 44.26
- step: 408576
  fire_reward: -805.99
  survival_pct: 77.7
  global_health: 44.64
- step: 409600
  fire_reward: -977.38
  survival_pct: 76.29
  global_health: 43.65
- step: 410624
  fire_reward: -1123.97
  survival_pct: 75.97
  global_health: 44.77
- step: 411648
  fire_reward: -1187.65
  survival_pct: 75.08
  global_health: 43.72
- step: 412672
  fire_reward: -1420.03
  survival_pct: 73.82
  global_health: 43.11
- step: 413696
  fire_reward: -1018.68
  survival_pct: 76.79
  global_health: 44.93
- step: 414720
  fire_reward: -1065.49
  survival_pct: 75.76
  global_health: 43.94
- step: 415744
  fire_reward: -808.14
  survival_pct: 77.08
  global_health: 44.4
- step: 416768
  fire_reward: -899.07
  survival_pct: 76.45
  global_health: 43.2
- step: 417792
  fire_reward: -631.28
  survival_pct: 77.73
  global_health: 44.37
- step: 418816
  fire_reward: -1052.45
  survival_pct: 75.76
  global_health: 45.31
- step: 419840
  fire_reward: -759.61
  survival_pct: 78.33
  global_health: 44.9
- step: 420864
  fire_reward: -620.22
  survival_pct: 78.33
  global_health: 46.0
- step: 421888
  fire_reward: -889.85
  survival_pct: 76.96
  global_health: 44.78
- step: 422912
  fire_reward: -1055.26
  survival_pct: 75.83
  global_health: 45.47
- step: 423936
  fire_reward: -763.21
  survival_pct: 77.05
  global_health: 44.02
- step: 424960
  fire_reward: -969.79
  survival_pct: 76.27
  global_health: 44.69
- step: 425984
  fire_reward: -1164.27
  survival_pct: 75.07
  global_health: 43.22
- step: 427008
  fire_reward: -263.63
  survival_pct: 80.49
  global_health: 46.23
- step: 428032
  fire_reward: -266.65
  survival_pct: 80.63
  global_health: 46.53
- step: 429056
  fire_reward: -678.06
  survival_pct: 78.33
  global_health: 45.09
- step: 430080
  fire_reward: -1115.96
  survival_pct: 75.56
  global_health: 45.64
- step: 431104
  fire_reward: -644.14
  survival_pct: 77.71
  global_health: 44.93
- step: 432128
  fire_reward: -1435.67
  survival_pct: 73.25
  global_health: 43.19
- step: 433152
  fire_reward: -968.64
  survival_pct: 76.46
  global_health: 44.68
- step: 434176
  fire_reward: -671.68
  survival_pct: 78.26
  global_health: 45.21
- step: 435200
  fire_reward: -814.77
  survival_pct: 77.22
  global_health: 44.43
- step: 436224
  fire_reward: -1038.86
  survival_pct: 75.67
  global_health: 44.15
- step: 437248
  fire_reward: -195.16
  survival_pct: 81.55
  global_health: 46.52
- step: 438272
  fire_reward: -834.73
  survival_pct: 77.72
  global_health: 45.31
- step: 439296
  fire_reward: -958.98
  survival_pct: 76.42
  global_health: 43.7
- step: 440320
  fire_reward: -751.84
  survival_pct: 77.46
  global_health: 43.71
- step: 441344
  fire_reward: -1221.27
  survival_pct: 74.31
  global_health: 43.86
- step: 442368
  fire_reward: -868.65
  survival_pct: 76.97
  global_health: 44.87
- step: 443392
  fire_reward: -599.58
  survival_pct: 79.14
  global_health: 46.07
- step: 444416
  fire_reward: -1227.3
  survival_pct: 74.64
  global_health: 43.77
- step: 445440
  fire_reward: -990.4
  survival_pct: 75.79
  global_health: 43.09
- step: 446464
  fire_reward: -521.89
  survival_pct: 78.62
  global_health: 45.64
- step: 447488
  fire_reward: -1025.59
  survival_pct: 76.3
  global_health: 44.72
- step: 448512
  fire_reward: -833.87
  survival_pct: 77.14
  global_health: 43.86
- step: 449536
  fire_reward: -709.37
  survival_pct: 78.08
  global_health: 45.03
- step: 450560
  fire_reward: -708.12
  survival_pct: 77.5
  global_health: 44.6
- step: 451584
  fire_reward: -633.56
  survival_pct: 77.73
  global_health: 44.48
- step: 452608
  fire_reward: -1043.82
  survival_pct: 76.33
  global_health: 44.81
- step: 453632
  fire_reward: -876.35
  survival_pct: 76.5
  global_health: 44.41
- step: 454656
  fire_reward: -1859.88
  survival_pct: 71.23
  global_health: 41.53
- step: 455680
  fire_reward: -1144.05
  survival_pct: 74.71
  global_health: 43.38
- step: 456704
  fire_reward: -1210.73
  survival_pct: 74.57
  global_health: 43.02
- step: 457728
  fire_reward: -1145.28
  survival_pct: 74.92
  global_health: 42.36
- step: 458752
  fire_reward: -1035.77
  survival_pct: 76.23
  global_health: 44.15
- step: 459776
  fire_reward: -1119.15
  survival_pct: 74.75
  global_health: 42.35
- step: 460800
  fire_reward: -1030.46
  survival_pct: 76.04
  global_health: 44.81
- step: 461824
  fire_reward: -815.77
  survival_pct: 76.67
  global_health: 44.72
- step: 462848
  fire_reward: -864.29
  survival_pct: 77.07
  global_health: 45.14
- step: 463872
  fire_reward: -630.81
  survival_pct: 78.27
  global_health: 45.12
- step: 464896
  fire_reward: -678.78
  survival_pct: 78.2
  global_health: 44.47
- step: 465920
  fire_reward: -887.53
  survival_pct: 76.67
  global_health: 44.56
- step: 466944
  fire_reward: -1199.11
  survival_pct: 74.51
  global_health: 42.98
- step: 467968
  fire_reward: -354.54
  survival_pct: 79.7
  global_health: 44.71
- step: 468992
  fire_reward: -590.98
  survival_pct: 78.84
  global_health: 46.08
- step: 470016
  fire_reward: -1011.51
  survival_pct: 75.63
  global_health: 44.14
- step: 471040
  fire_reward: -850.44
  survival_pct: 76.79
  global_health: 44.56
- step: 472064
  fire_reward: -910.49
  survival_pct: 76.93
  global_health: 44.35
- step: 473088
  fire_reward: -704.09
  survival_pct: 77.65
  global_health: 44.27
- step: 474112
  fire_reward: -976.2
  survival_pct: 76.32
  global_health: 44.26
- step: 475136
  fire_reward: -955.21
  survival_pct: 76.8
  global_health: 45.44
- step: 476160
  fire_reward: -926.61
  survival_pct: 76.06
  global_health: 44.09
- step: 477184
  fire_reward: -1235.44
  survival_pct: 75.0
  global_health: 42.83
- step: 478208
  fire_reward: -294.31
  survival_pct: 80.24
  global_health: 44.81
- step: 479232
  fire_reward: -1282.61
  survival_pct: 73.46
  global_health: 42.74
- step: 480256
  fire_reward: -1212.31
  survival_pct: 74.91
  global_health: 44.22
- step: 481280
  fire_reward: -727.97
  survival_pct: 76.86
  global_health: 43.52
- step: 482304
  fire_reward: -890.21
  survival_pct: 76.93
  global_health: 44.33
- step: 483328
  fire_reward: -995.64
  survival_pct: 76.32
  global_health: 45.09
- step: 484352
  fire_reward: -982.99
  survival_pct: 75.71
  global_health: 43.88
- step: 485376
  fire_reward: -1326.43
  survival_pct: 73.67
  global_health: 42.2
- step: 486400
  fire_reward: -1065.12
  survival_pct: 75.58
  global_health: 44.17
- step: 487424
  fire_reward: -1021.9
  survival_pct: 75.29
  global_health: 43.46
- step: 488448
  fire_reward: -1079.22
  survival_pct: 75.26
  global_health: 43.68
- step: 489472
  fire_reward: -1356.69
  survival_pct: 73.83
  global_health: 42.72
- step: 490496
  fire_reward: -659.34
  survival_pct: 78.6
  global_health: 45.94
- step: 491520
  fire_reward: -701.12
  survival_pct: 77.78
  global_health: 45.1
- step: 492544
  fire_reward: -415.01
  survival_pct: 80.08
  global_health: 45.84
- step: 493568
  fire_reward: -771.91
  survival_pct: 77.78
  global_health: 44.68
- step: 494592
  fire_reward: -1143.77
  survival_pct: 74.72
  global_health: 43.26
- step: 495616
  fire_reward: -1321.75
  survival_pct: 74.2
  global_health: 43.3
- step: 496640
  fire_reward: -1108.14
  survival_pct: 74.73
  global_health: 42.82
- step: 497664
  fire_reward: -1131.41
  survival_pct: 74.86
  global_health: 43.65
- step: 498688
  fire_reward: -1014.64
  survival_pct: 76.33
  global_health: 44.01
- step: 499712
  fire_reward: -1289.0
  survival_pct: 74.17
  global_health: 43.25
- step: 500736
  fire_reward: -820.95
  survival_pct: 76.67
  global_health: 44.38
- step: 501760
  fire_reward: -909.48
  survival_pct: 76.74
  global_health: 44.72
- step: 502784
  fire_reward: -1146.61
  survival_pct: 75.45
  global_health: 43.2
- step: 503808
  fire_reward: -814.59
  survival_pct: 77.04
  global_health: 44.32
- step: 504832
  fire_reward: -739.3
  survival_pct: 77.2
  global_health: 44.22
- step: 505856
  fire_reward: -871.17
  survival_pct: 77.08
  global_health: 44.05
- step: 506880
  fire_reward: -651.89
  survival_pct: 77.88
  global_health: 45.55
- step: 507904
  fire_reward: -802.17
  survival_pct: 77.67
  global_health: 45.02
- step: 508928
  fire_reward: -631.78
  survival_pct: 78.1
  global_health: 45.42
- step: 509952
  fire_reward: -1043.04
  survival_pct: 75.65
  global_health: 43.76
- step: 510976
  fire_reward: -1037.7
  survival_pct: 75.61
  global_health: 42.52
- step: 512000
  fire_reward: -470.23
  survival_pct: 79.52
  global_health: 44.93
- step: 513024
  fire_reward: -875.47
  survival_pct: 76.75
  global_health: 45.26
- step: 514048
  fire_reward: -1006.06
  survival_pct: 76.6
  global_health: 43.95
- step: 515072
  fire_reward: -1042.95
  survival_pct: 75.35
  global_health: 43.38
- step: 516096
  fire_reward: -938.53
  survival_pct: 77.5
  global_health: 44.21
- step: 517120
  fire_reward: -1005.95
  survival_pct: 75.9
  global_health: 44.03
- step: 518144
  fire_reward: -738.36
  survival_pct: 76.88
  global_health: 43.87
- step: 519168
  fire_reward: -1457.58
  survival_pct: 73.33
  global_health: 43.13
- step: 520192
  fire_reward: -661.26
  survival_pct: 78.08
  global_health: 45.09
- step: 521216
  fire_reward: -677.06
  survival_pct: 76.97
  global_health: 43.36
- step: 522240
  fire_reward: -1041.08
  survival_pct: 75.58
  global_health: 43.2
- step: 523264
  fire_reward: -660.69
  survival_pct: 77.92
  global_health: 43.94
- step: 524288
  fire_reward: -793.68
  survival_pct: 77.24
  global_health: 43.81
- step: 525312
  fire_reward: -765.79
  survival_pct: 77.63
  global_health: 45.17
- step: 526336
  fire_reward: -789.8
  survival_pct: 76.81
  global_health: 43.62
- step: 527360
  fire_reward: -365.47
  survival_pct: 79.37
  global_health: 44.91
- step: 528384
  fire_reward: -656.84
  survival_pct: 77.26
  global_health: 43.34
- step: 529408
  fire_reward: -1168.48
  survival_pct: 75.14
  global_health: 44.6
- step: 530432
  fire_reward: -782.12
  survival_pct: 77.44
  global_health: 44.81
- step: 531456
  fire_reward: -993.29
  survival_pct: 75.61
  global_health: 42.34
- step: 532480
  fire_reward: -840.95
  survival_pct: 77.07
  global_health: 44.71
- step: 533504
  fire_reward: -1210.62
  survival_pct: 74.65
  global_health: 43.68
- step: 534528
  fire_reward: -889.55
  survival_pct: 77.13
  global_health: 45.64
- step: 535552
  fire_reward: -828.47
  survival_pct: 76.74
  global_health: 43.8
- step: 536576
  fire_reward: -559.35
  survival_pct: 78.4
  global_health: 45.3
- step: 537600
  fire_reward: -1007.59
  survival_pct: 76.6
  global_health: 44.73
- step: 538624
  fire_reward: -884.82
  survival_pct: 77.3
  global_health: 44.82
- step: 539648
  fire_reward: -1043.46
  survival_pct: 75.98
  global_health: 43.92
- step: 540672
  fire_reward: -740.76
  survival_pct: 77.44
  global_health: 44.75
- step: 541696
  fire_reward: -924.69
  survival_pct: 76.48
  global_health: 43.43
- step: 542720
  fire_reward: -557.94
  survival_pct: 78.69
  global_health: 44.82
- step: 543744
  fire_reward: -886.89
  survival_pct: 76.3
  global_health: 43.9
- step: 544768
  fire_reward: -1238.16
  survival_pct: 74.67
  global_health: 42.96
- step: 545792
  fire_reward: -1097.3
  survival_pct: 75.72
  global_health: 44.02
- step: 546816
  fire_reward: -839.95
  survival_pct: 77.05
  global_health: 45.1
- step: 547840
  fire_reward: -682.35
  survival_pct: 78.04
  global_health: 45.1
- step: 548864
  fire_reward: -987.09
  survival_pct: 76.23
  global_health: 44.63
- step: 549888
  fire_reward: -846.84
  survival_pct: 76.86
  global_health: 44.31
- step: 550912
  fire_reward: -912.55
  survival_pct: 76.75
  global_health: 46.16
- step: 551936
  fire_reward: -275.65
  survival_pct: 80.35
  global_health: 45.23
- step: 552960
  fire_reward: -762.07
  survival_pct: 77.18
  global_health: 44.46
- step: 553984
  fire_reward: -530.59
  survival_pct: 79.1
  global_health: 45.1
- step: 555008
  fire_reward: -756.57
  survival_pct: 76.8
  global_health: 44.31
- step: 556032
  fire_reward: -297.86
  survival_pct: 80.79
  global_health: 46.84
- step: 557056
  fire_reward: -562.08
  survival_pct: 78.59
  global_health: 44.91
- step: 558080
  fire_reward: -861.25
  survival_pct: 76.75
  global_health: 44.48
- step: 559104
  fire_reward: -1112.02
  survival_pct: 75.34
  global_health: 43.58
- step: 560128
  fire_reward: -665.65
  survival_pct: 77.78
  global_health: 44.34
- step: 561152
  fire_reward: -1005.08
  survival_pct: 76.14
  global_health: 42.79
- step: 562176
  fire_reward: -746.27
  survival_pct: 77.87
  global_health: 44.23
- step: 563200
  fire_reward: -614.78
  survival_pct: 78.1
  global_health: 45.0
- step: 564224
  fire_reward: -1232.9
  survival_pct: 74.49
  global_health: 43.57
- step: 565248
  fire_reward: -1165.13
  survival_pct: 75.0
  global_health: 43.97
- step: 566272
  fire_reward: -638.64
  survival_pct: 78.17
  global_health: 43.99
- step: 567296
  fire_reward: -1334.36
  survival_pct: 73.89
  global_health: 43.31
- step: 568320
  fire_reward: -867.5
  survival_pct: 76.6
  global_health: 44.66
- step: 569344
  fire_reward: -1011.25
  survival_pct: 76.43
  global_health: 44.21
- step: 570368
  fire_reward: -887.51
  survival_pct: 76.85
  global_health: 44.63
- step: 571392
  fire_reward: -917.44
  survival_pct: 76.11
  global_health: 44.37
- step: 572416
  fire_reward: -649.14
  survival_pct: 78.08
  global_health: 45.3
- step: 573440
  fire_reward: -770.59
  survival_pct: 76.46
  global_health: 42.15
- step: 574464
  fire_reward: -817.94
  survival_pct: 76.86
  global_health: 43.48
- step: 575488
  fire_reward: -988.59
  survival_pct: 76.29
  global_health: 44.61
- step: 576512
  fire_reward: -1089.31
  survival_pct: 76.28
  global_health: 43.61
- step: 577536
  fire_reward: -1239.52
  survival_pct: 75.08
  global_health: 43.53
- step: 578560
  fire_reward: -580.22
  survival_pct: 79.28
  global_health: 45.44
- step: 579584
  fire_reward: -937.0
  survival_pct: 76.09
  global_health: 43.13
- step: 580608
  fire_reward: -1488.31
  survival_pct: 72.41
  global_health: 42.45
- step: 581632
  fire_reward: -926.94
  survival_pct: 76.51
  global_health: 44.66
- step: 582656
  fire_reward: -1309.5
  survival_pct: 73.73
  global_health: 43.17
- step: 583680
  fire_reward: -658.09
  survival_pct: 77.92
  global_health: 43.5
- step: 584704
  fire_reward: -721.51
  survival_pct: 78.0
  global_health: 46.03
- step: 585728
  fire_reward: -707.59
  survival_pct: 77.75
  global_health: 44.15
- step: 586752
  fire_reward: -1195.07
  survival_pct: 75.71
  global_health: 44.34
- step: 587776
  fire_reward: -493.67
  survival_pct: 78.6
  global_health: 44.86
- step: 588800
  fire_reward: -951.63
  survival_pct: 76.36
  global_health: 44.55
- step: 589824
  fire_reward: -1211.64
  survival_pct: 74.53
  global_health: 42.55
- step: 590848
  fire_reward: -981.53
  survival_pct: 76.13
  global_health: 44.7
- step: 591872
  fire_reward: -761.89
  survival_pct: 78.07
  global_health: 46.11
- step: 592896
  fire_reward: -689.47
  survival_pct: 77.87
  global_health: 45.34
- step: 593920
  fire_reward: -1059.54
  survival_pct: 75.07
  global_health: 44.71
- step: 594944
  fire_reward: -955.65
  survival_pct: 75.8
  global_health: 43.6
- step: 595968
  fire_reward: -874.13
  survival_pct: 76.67
  global_health: 44.08
- step: 596992
  fire_reward: -498.51
  survival_pct: 78.58
  global_health: 44.73
- step: 598016
  fire_reward: -730.6
  survival_pct: 77.96
  global_health: 45.19
- step: 599040
  fire_reward: -662.49
  survival_pct: 78.25
  global_health: 45.35
- step: 600064
  fire_reward: -850.15
  survival_pct: 76.73
  global_health: 43.91
- step: 601088
  fire_reward: -705.68
  survival_pct: 77.71
  global_health: 44.92
- step: 602112
  fire_reward: -529.69
  survival_pct: 79.03
  global_health: 45.43
- step: 603136
  fire_reward: -716.62
  survival_pct: 78.17
  global_health: 45.28
- step: 604160
  fire_reward: -848.5
  survival_pct: 77.42
  global_health: 45.15
- step: 605184
  fire_reward: -888.65
  survival_pct: 76.87
  global_health: 44.28
- step: 606208
  fire_reward: -895.41
  survival_pct: 76.73
  global_health: 45.13
- step: 607232
  fire_reward: -1185.17
  survival_pct: 74.92
  global_health: 44.06
- step: 608256
  fire_reward: -554.81
  survival_pct: 78.89
  global_health: 45.71
- step: 609280
  fire_reward: -1140.92
  survival_pct: 74.86
  global_health: 42.87
- step: 610304
  fire_reward: -960.36
  survival_pct: 76.03
  global_health: 43.5
- step: 611328
  fire_reward: -797.74
  survival_pct: 77.12
  global_health: 45.0
- step: 612352
  fire_reward: -796.51
  survival_pct: 77.27
  global_health: 45.12
- step: 613376
  fire_reward: -1100.51
  survival_pct: 75.62
  global_health: 43.71
- step: 614400
  fire_reward: -727.67
  survival_pct: 78.03
  global_health: 45.87
- step: 615424
  fire_reward: -1325.98
  survival_pct: 74.0
  global_health: 43.1
- step: 616448
  fire_reward: -816.59
  survival_pct: 76.73
  global_health: 43.79
- step: 617472
  fire_reward: -1128.86
  survival_pct: 74.86
  global_health: 43.95
- step: 618496
  fire_reward: -1004.16
  survival_pct: 76.41
  global_health: 44.16
- step: 619520
  fire_reward: -553.58
  survival_pct: 78.68
  global_health: 44.58
- step: 620544
  fire_reward: -818.94
  survival_pct: 76.53
  global_health: 43.52
- step: 621568
  fire_reward: -1205.79
  survival_pct: 74.51
  global_health: 42.94
- step: 622592
  fire_reward: -1252.87
  survival_pct: 74.63
  global_health: 43.21
- step: 623616
  fire_reward: -910.39
  survival_pct: 76.41
  global_health: 43.8
- step: 624640
  fire_reward: -1115.05
  survival_pct: 75.22
  global_health: 43.48
- step: 625664
  fire_reward: -850.64
  survival_pct: 77.2
  global_health: 44.54
- step: 626688
  fire_reward: -687.03
  survival_pct: 77.33
  global_health: 43.95
- step: 627712
  fire_reward: -1184.37
  survival_pct: 75.25
  global_health: 43.91
- step: 628736
  fire_reward: -710.85
  survival_pct: 78.17
  global_health: 45.39
- step: 629760
  fire_reward: -683.16
  survival_pct: 78.4
  global_health: 45.51
- step: 630784
  fire_reward: -1161.18
  survival_pct: 75.37
  global_health: 44.04
- step: 631808
  fire_reward: -885.02
  survival_pct: 76.27
  global_health: 44.15
- step: 632832
  fire_reward: -593.04
  survival_pct: 78.77
  global_health: 45.82
- step: 633856
  fire_reward: -755.26
  survival_pct: 77.29
  global_health: 45.11
- step: 634880
  fire_reward: -917.37
  survival_pct: 76.32
  global_health: 44.34
- step: 635904
  fire_reward: -748.36
  survival_pct: 78.05
  global_health: 45.9
- step: 636928
  fire_reward: -1334.2
  survival_pct: 74.4
  global_health: 44.25
- step: 637952
  fire_reward: -1083.82
  survival_pct: 75.45
  global_health: 43.11
- step: 638976
  fire_reward: -586.91
  survival_pct: 78.72
  global_health: 46.29
- step: 640000
  fire_reward: -1305.49
  survival_pct: 74.4
  global_health: 43.69
- step: 641024
  fire_reward: -1018.7
  survival_pct: 75.65
  global_health: 44.13
- step: 642048
  fire_reward: -971.46
  survival_pct: 75.83
  global_health: 44.12
- step: 643072
  fire_reward: -893.67
  survival_pct: 76.52
  global_health: 45.29
- step: 644096
  fire_reward: -608.16
  survival_pct: 78.89
  global_health: 45.51
- step: 645120
  fire_reward: -592.15
  survival_pct: 78.77
  global_health: 46.06
- step: 646144
  fire_reward: -418.76
  survival_pct: 79.58
  global_health: 45.13
- step: 647168
  fire_reward: -578.88
  survival_pct: 78.96
  global_health: 45.88
- step: 648192
  fire_reward: -1062.04
  survival_pct: 75.8
  global_health: 44.29
- step: 649216
  fire_reward: -967.46
  survival_pct: 76.3
  global_health: 44.22
- step: 650240
  fire_reward: -1242.47
  survival_pct: 73.46
  global_health: 42.4
- step: 651264
  fire_reward: -1092.07
  survival_pct: 75.4
  global_health: 44.16
- step: 652288
  fire_reward: -542.12
  survival_pct: 79.13
  global_health: 46.61
- step: 653312
  fire_reward: -850.27
  survival_pct: 76.76
  global_health: 44.75
- step: 654336
  fire_reward: -980.16
  survival_pct: 75.97
  global_health: 43.61
- step: 655360
  fire_reward: -1419.78
  survival_pct: 73.17
  global_health: 43.23
- step: 656384
  fire_reward: -755.15
  survival_pct: 77.15
  global_health: 43.9
- step: 657408
  fire_reward: -869.08
  survival_pct: 76.94
  global_health: 44.3
- step: 658432
  fire_reward: -895.66
  survival_pct: 76.74
  global_health: 45.13
- step: 659456
  fire_reward: -628.78
  survival_pct: 78.21
  global_health: 44.91
- step: 660480
  fire_reward: -1261.98
  survival_pct: 74.8
  global_health: 44.16
- step: 661504
  fire_reward: -391.79
  survival_pct: 78.94
  global_health: 44.85
- step: 662528
  fire_reward: -1019.33
  survival_pct: 76.09
  global_health: 44.07
- step: 663552
  fire_reward: -879.2
  survival_pct: 76.67
  global_health: 44.13
- step: 664576
  fire_reward: -847.94
  survival_pct: 77.78
  global_health: 45.24
- step: 665600
  fire_reward: -1413.51
  survival_pct: 73.77
  global_health: 43.01
- step: 666624
  fire_reward: -1192.37
  survival_pct: 75.08
  global_health: 43.49
- step: 667648
  fire_reward: -645.55
  survival_pct: 78.64
  global_health: 45.23
- step: 668672
  fire_reward: -737.25
  survival_pct: 77.5
  global_health: 44.86
- step: 669696
  fire_reward: -710.2
  survival_pct: 77.9
  global_health: 46.3
- step: 670720
  fire_reward: -957.52
  survival_pct: 76.3
  global_health: 44.7
- step: 671744
  fire_reward: -426.2
  survival_pct: 79.44
  global_health: 45.46
- step: 672768
  fire_reward: -959.99
  survival_pct: 76.55
  global_health: 43.8
- step: 673792
  fire_reward: -1157.86
  survival_pct: 75.09
  global_health: 44.14
- step: 674816
  fire_reward: -955.87
  survival_pct: 76.4
  global_health: 44.99
- step: 675840
  fire_reward: -908.44
  survival_pct: 77.22
  global_health: 45.16
- step: 676864
  fire_reward: -987.45
  survival_pct: 77.04
  global_health: 45.03
- step: 677888
  fire_reward: -1036.0
  survival_pct: 75.58
  global_health: 44.8
- step: 678912
  fire_reward: -470.59
  survival_pct: 79.42
  global_health: 44.91
- step: 679936
  fire_reward: -685.11
  survival_pct: 77.28
  global_health: 44.54
- step: 680960
  fire_reward: -473.42
  survival_pct: 78.96
  global_health: 45.27
- step: 681984
  fire_reward: -970.88
  survival_pct: 76.59
  global_health: 44.83
- step: 683008
  fire_reward: -999.08
  survival_pct: 75.98
  global_health: 45.16
- step: 684032
  fire_reward: -812.71
  survival_pct: 77.17
  global_health: 45.15
- step: 685056
  fire_reward: -1276.19
  survival_pct: 74.44
  global_health: 43.27
- step: 686080
  fire_reward: -604.08
  survival_pct: 78.15
  global_health: 44.86
- step: 687104
  fire_reward: -531.97
  survival_pct: 79.31
  global_health: 45.1
- step: 688128
  fire_reward: -1005.6
  survival_pct: 75.87
  global_health: 43.53
- step: 689152
  fire_reward: -1127.24
  survival_pct: 75.51
  global_health: 44.55
- step: 690176
  fire_reward: -807.87
  survival_pct: 77.5
  global_health: 44.53
- step: 691200
  fire_reward: -1218.1
  survival_pct: 74.7
  global_health: 43.21
- step: 692224
  fire_reward: -817.56
  survival_pct: 76.87
  global_health: 43.62
- step: 693248
  fire_reward: -1017.74
  survival_pct: 76.23
  global_health: 44.97
- step: 694272
  fire_reward: -884.99
  survival_pct: 76.6
  global_health: 44.58
- step: 695296
  fire_reward: -919.87
  survival_pct: 76.6
  global_health: 44.43
- step: 696320
  fire_reward: -1065.18
  survival_pct: 75.42
  global_health: 42.34
- step: 697344
  fire_reward: -492.85
  survival_pct: 78.67
  global_health: 44.99
- step: 698368
  fire_reward: -934.24
  survival_pct: 76.43
  global_health: 44.53
- step: 699392
  fire_reward: -1048.81
  survival_pct: 75.93
  global_health: 44.34
- step: 700416
  fire_reward: -475.65
  survival_pct: 79.13
  global_health: 45.19
- step: 701440
  fire_reward: -1155.81
  survival_pct: 75.19
  global_health: 43.01
- step: 702464
  fire_reward: -862.0
  survival_pct: 76.89
  global_health: 44.58
- step: 703488
  fire_reward: -987.98
  survival_pct: 76.5
  global_health: 43.54
- step: 704512
  fire_reward: -919.49
  survival_pct: 76.3
  global_health: 44.14
- step: 705536
  fire_reward: -911.83
  survival_pct: 76.08
  global_health: 43.28
- step: 706560
  fire_reward: -605.35
  survival_pct: 78.61
  global_health: 44.5
- step: 707584
  fire_reward: -184.34
  survival_pct: 81.01
  global_health: 46.57
- step: 708608
  fire_reward: -1111.95
  survival_pct: 75.06
  global_health: 42.48
- step: 709632
  fire_reward: -457.07
  survival_pct: 79.37
  global_health: 45.49
- step: 710656
  fire_reward: -1019.21
  survival_pct: 75.8
  global_health: 44.24
- step: 711680
  fire_reward: -1308.69
  survival_pct: 74.24
  global_health: 44.18
- step: 712704
  fire_reward: -1085.08
  survival_pct: 75.8
  global_health: 44.26
- step: 713728
  fire_reward: -974.37
  survival_pct: 75.9
  global_health: 43.37
- step: 714752
  fire_reward: -1367.85
  survival_pct: 74.0
  global_health: 42.48
- step: 715776
  fire_reward: -860.85
  survival_pct: 77.17
  global_health: 44.21
- step: 716800
  fire_reward: -461.49
  survival_pct: 79.31
  global_health: 45.19
- step: 717824
  fire_reward: -1195.52
  survival_pct: 75.0
  global_health: 43.75
- step: 718848
  fire_reward: -638.78
  survival_pct: 78.87
  global_health: 45.95
- step: 719872
  fire_reward: -1539.7
  survival_pct: 72.46
  global_health: 42.76
- step: 720896
  fire_reward: -813.89
  survival_pct: 77.2
  global_health: 45.82
- step: 721920
  fire_reward: -955.54
  survival_pct: 76.09
  global_health: 43.34
- step: 722944
  fire_reward: -768.55
  survival_pct: 77.22
  global_health: 44.14
- step: 723968
  fire_reward: -807.77
  survival_pct: 77.03
  global_health: 44.42
- step: 724992
  fire_reward: -754.95
  survival_pct: 77.74
  global_health: 45.22
- step: 726016
  fire_reward: -722.23
  survival_pct: 77.67
  global_health: 45.3
- step: 727040
  fire_reward: -800.32
  survival_pct: 76.94
  global_health: 44.53
- step: 728064
  fire_reward: -1018.04
  survival_pct: 76.0
  global_health: 44.86
- step: 729088
  fire_reward: -1423.97
  survival_pct: 74.03
  global_health: 44.96
- step: 730112
  fire_reward: -415.83
  survival_pct: 79.93
  global_health: 45.01
- step: 731136
  fire_reward: -753.93
  survival_pct: 77.9
  global_health: 44.78
- step: 732160
  fire_reward: -987.96
  survival_pct: 76.43
  global_health: 44.11
- step: 733184
  fire_reward: -1084.71
  survival_pct: 75.27
  global_health: 43.52
- step: 734208
  fire_reward: -864.9
  survival_pct: 77.22
  global_health: 45.62
- step: 735232
  fire_reward: -1219.42
  survival_pct: 74.58
  global_health: 43.41
- step: 736256
  fire_reward: -1393.43
  survival_pct: 73.26
  global_health: 43.12
- step: 737280
  fire_reward: -915.71
  survival_pct: 77.1
  global_health: 45.24
- step: 738304
  fire_reward: -1420.16
  survival_pct: 73.33
  global_health: 42.9
- step: 739328
  fire_reward: -883.43
  survival_pct: 76.23
  global_health: 43.76
- step: 740352
  fire_reward: -986.73
  survival_pct: 76.06
  global_health: 43.34
- step: 741376
  fire_reward: -419.72
  survival_pct: 79.49
  global_health: 45.96
- step: 742400
  fire_reward: -876.78
  survival_pct: 77.53
  global_health: 44.98
- step: 743424
  fire_reward: -951.2
  survival_pct: 76.19
  global_health: 44.12
- step: 744448
  fire_reward: -561.42
  survival_pct: 78.57
  global_health: 44.37
- step: 745472
  fire_reward: -1029.3
  survival_pct: 76.23
  global_health: 44.2
- step: 746496
  fire_reward: -580.81
  survival_pct: 78.11
  global_health: 43.54
- step: 747520
  fire_reward: -898.76
  survival_pct: 76.74
  global_health: 44.15
- step: 748544
  fire_reward: -841.87
  survival_pct: 77.25
  global_health: 44.47
- step: 749568
  fire_reward: -743.2
  survival_pct: 77.73
  global_health: 45.28
- step: 750592
  fire_reward: -1185.57
  survival_pct: 74.94
  global_health: 44.1
- step: 751616
  fire_reward: -1206.67
  survival_pct: 74.85
  global_health: 44.29
- step: 752640
  fire_reward: -672.4
  survival_pct: 78.19
  global_health: 46.23
- step: 753664
  fire_reward: -837.79
  survival_pct: 76.03
  global_health: 44.3
- step: 754688
  fire_reward: -1385.48
  survival_pct: 74.02
  global_health: 44.28
- step: 755712
  fire_reward: -786.59
  survival_pct: 76.89
  global_health: 44.05
- step: 756736
  fire_reward: -860.49
  survival_pct: 76.88
  global_health: 45.03
- step: 757760
  fire_reward: -1150.57
  survival_pct: 75.1
  global_health: 44.81
- step: 758784
  fire_reward: -1009.66
  survival_pct: 75.48
  global_health: 43.09
- step: 759808
  fire_reward: -486.08
  survival_pct: 79.09
  global_health: 45.11
- step: 760832
  fire_reward: -1041.73
  survival_pct: 75.76
  global_health: 43.33
- step: 761856
  fire_reward: -1026.96
  survival_pct: 75.63
  global_health: 44.83
- step: 762880
  fire_reward: -1191.42
  survival_pct: 75.0
  global_health: 44.06
- step: 763904
  fire_reward: -1056.09
  survival_pct: 75.3
  global_health: 43.59
- step: 764928
  fire_reward: -803.5
  survival_pct: 77.44
  global_health: 44.68
- step: 765952
  fire_reward: -886.19
  survival_pct: 76.03
  global_health: 44.43
- step: 766976
  fire_reward: -1127.94
  survival_pct: 75.37
  global_health: 43.83
- step: 768000
  fire_reward: -522.68
  survival_pct: 78.7
  global_health: 45.45
- step: 769024
  fire_reward: -914.35
  survival_pct: 76.25
  global_health: 44.59
- step: 770048
  fire_reward: -666.15
  survival_pct: 78.11
  global_health: 44.78
- step: 771072
  fire_reward: -804.05
  survival_pct: 76.32
  global_health: 44.2
- step: 772096
  fire_reward: -901.08
  survival_pct: 76.08
  global_health: 43.69
- step: 773120
  fire_reward: -1031.43
  survival_pct: 75.08
  global_health: 42.43
- step: 774144
  fire_reward: -571.34
  survival_pct: 78.53
  global_health: 45.51
- step: 775168
  fire_reward: -1063.29
  survival_pct: 76.29
  global_health: 44.97
- step: 776192
  fire_reward: -1066.76
  survival_pct: 75.45
  global_health: 44.13
- step: 777216
  fire_reward: -769.74
  survival_pct: 77.65
  global_health: 44.39
- step: 778240
  fire_reward: -1250.15
  survival_pct: 74.24
  global_health: 44.16
- step: 779264
  fire_reward: -858.45
  survival_pct: 77.07
  global_health: 43.81
- step: 780288
  fire_reward: -993.42
  survival_pct: 75.93
  global_health: 44.65
- step: 781312
  fire_reward: -880.49
  survival_pct: 76.09
  global_health: 44.32
- step: 782336
  fire_reward: -1037.35
  survival_pct: 75.27
  global_health: 43.42
- step: 783360
  fire_reward: -1049.96
  survival_pct: 76.45
  global_health: 44.54
- step: 784384
  fire_reward: -422.37
  survival_pct: 79.6
  global_health: 45.65
- step: 785408
  fire_reward: -1027.76
  survival_pct: 76.17
  global_health: 43.93
- step: 786432
  fire_reward: -844.2
  survival_pct: 76.3
  global_health: 43.55
- step: 787456
  fire_reward: -1112.19
  survival_pct: 75.43
  global_health: 44.9
- step: 788480
  fire_reward: -1194.18
  survival_pct: 74.7
  global_health: 44.02
- step: 789504
  fire_reward: -1034.38
  survival_pct: 75.3
  global_health: 43.51
- step: 790528
  fire_reward: -949.51
  survival_pct: 76.09
  global_health: 43.84
- step: 791552
  fire_reward: -944.99
  survival_pct: 76.52
  global_health: 45.03
- step: 792576
  fire_reward: -980.07
  survival_pct: 75.83
  global_health: 43.68
- step: 793600
  fire_reward: -759.99
  survival_pct: 77.89
  global_health: 45.08
- step: 794624
  fire_reward: -1130.24
  survival_pct: 74.93
  global_health: 43.98
- step: 795648
  fire_reward: -705.73
  survival_pct: 77.78
  global_health: 44.02
- step: 796672
  fire_reward: -872.08
  survival_pct: 76.82
  global_health: 44.48
- step: 797696
  fire_reward: -441.56
  survival_pct: 79.92
  global_health: 46.58
- step: 798720
  fire_reward: -626.14
  survival_pct: 78.33
  global_health: 44.92
- step: 799744
  fire_reward: -864.84
  survival_pct: 76.81
  global_health: 45.0
- step: 800768
  fire_reward: -582.8
  survival_pct: 78.87
  global_health: 46.03
- step: 801792
  fire_reward: -779.3
  survival_pct: 77.46
  global_health: 45.25
- step: 802816
  fire_reward: -377.84
  survival_pct: 79.92
  global_health: 44.7
- step: 803840
  fire_reward: -852.99
  survival_pct: 76.67
  global_health: 44.57
- step: 804864
  fire_reward: -1184.95
  survival_pct: 75.24
  global_health: 43.98
- step: 805888
  fire_reward: -797.42
  survival_pct: 77.83
  global_health: 45.67
- step: 806912
  fire_reward: -929.75
  survival_pct: 76.27
  global_health: 43.86
- step: 807936
  fire_reward: -378.14
  survival_pct: 80.06
  global_health: 44.83
- step: 808960
  fire_reward: -1134.21
  survival_pct: 74.36
  global_health: 41.6
- step: 809984
  fire_reward: -732.03
  survival_pct: 77.22
  global_health: 44.29
- step: 811008
  fire_reward: -618.61
  survival_pct: 78.14
  global_health: 44.85
- step: 812032
  fire_reward: -637.85
  survival_pct: 77.78
  global_health: 44.99
- step: 813056
  fire_reward: -593.3
  survival_pct: 79.04
  global_health: 45.95
- step: 814080
  fire_reward: -1117.36
  survival_pct: 75.27
  global_health: 44.19
- step: 815104
  fire_reward: -353.97
  survival_pct: 79.78
  global_health: 45.94
- step: 816128
  fire_reward: -1184.63
  survival_pct: 75.22
  global_health: 44.95
- step: 817152
  fire_reward: -540.25
  survival_pct: 79.28
  global_health: 45.33
- step: 818176
  fire_reward: -819.85
  survival_pct: 77.38
  global_health: 44.82
- step: 819200
  fire_reward: -1225.38
  survival_pct: 74.52
  global_health: 43.57
- step: 820224
  fire_reward: -818.21
  survival_pct: 77.1
  global_health: 44.6
- step: 821248
  fire_reward: -811.44
  survival_pct: 77.06
  global_health: 43.78
- step: 822272
  fire_reward: -922.08
  survival_pct: 76.49
  global_health: 43.94
- step: 823296
  fire_reward: -857.84
  survival_pct: 76.81
  global_health: 44.01
- step: 824320
  fire_reward: -1207.53
  survival_pct: 74.54
  global_health: 43.02
- step: 825344
  fire_reward: -578.72
  survival_pct: 78.52
  global_health: 44.85
- step: 826368
  fire_reward: -394.46
  survival_pct: 79.64
  global_health: 45.26
- step: 827392
  fire_reward: -825.39
  survival_pct: 76.89
  global_health: 44.04
- step: 828416
  fire_reward: -669.72
  survival_pct: 78.83
  global_health: 45.62
- step: 829440
  fire_reward: -951.33
  survival_pct: 76.42
  global_health: 44.25
- step: 830464
  fire_reward: -404.82
  survival_pct: 79.7
  global_health: 45.14
- step: 831488
  fire_reward: -585.69
  survival_pct: 78.4
  global_health: 44.63
- step: 832512
  fire_reward: -1186.44
  survival_pct: 75.63
  global_health: 45.23
- step: 833536
  fire_reward: -1454.37
  survival_pct: 73.41
  global_health: 43.18
- step: 834560
  fire_reward: -1157.59
  survival_pct: 75.14
  global_health: 44.08
- step: 835584
  fire_reward: -731.73
  survival_pct: 77.1
  global_health: 42.86
- step: 836608
  fire_reward: -770.39
  survival_pct: 77.56
  global_health: 43.8
- step: 837632
  fire_reward: -1024.92
  survival_pct: 76.08
  global_health: 44.38
- step: 838656
  fire_reward: -913.91
  survival_pct: 76.87
  global_health: 45.26
- step: 839680
  fire_reward: -1087.28
  survival_pct: 75.36
  global_health: 42.75
- step: 840704
  fire_reward: -1097.73
  survival_pct: 75.42
  global_health: 43.69
- step: 841728
  fire_reward: -803.93
  survival_pct: 77.08
  global_health: 44.08
- step: 842752
  fire_reward: -821.98
  survival_pct: 77.39
  global_health: 45.77
- step: 843776
  fire_reward: -1027.51
  survival_pct: 75.56
  global_health: 44.53
- step: 844800
  fire_reward: -918.11
  survival_pct: 76.29
  global_health: 44.46
- step: 845824
  fire_reward: -1271.77
  survival_pct: 74.17
  global_health: 42.36
- step: 846848
  fire_reward: -946.17
  survival_pct: 75.72
  global_health: 44.61
- step: 847872
  fire_reward: -378.35
  survival_pct: 79.57
  global_health: 44.62
- step: 848896
  fire_reward: -717.55
  survival_pct: 77.2
  global_health: 45.04
- step: 849920
  fire_reward: -1157.28
  survival_pct: 74.7
  global_health: 43.66
- step: 850944
  fire_reward: -949.93
  survival_pct: 76.03
  global_health: 44.26
- step: 851968
  fire_reward: -708.05
  survival_pct: 77.4
  global_health: 44.61
- step: 852992
  fire_reward: -953.27
  survival_pct: 77.01
  global_health: 45.02
- step: 854016
  fire_reward: -1002.72
  survival_pct: 76.11
  global_health: 44.76
- step: 855040
  fire_reward: -980.76
  survival_pct: 75.87
  global_health: 43.66
- step: 856064
  fire_reward: -1035.16
  survival_pct: 75.76
  global_health: 43.6
- step: 857088
  fire_reward: -1353.15
  survival_pct: 73.4
  global_health: 42.68
- step: 858112
  fire_reward: -1088.11
  survival_pct: 75.22
  global_health: 43.49
- step: 859136
  fire_reward: -518.91
  survival_pct: 78.68
  global_health: 45.52
- step: 860160
  fire_reward: -683.08
  survival_pct: 77.95
  global_health: 45.24
- step: 861184
  fire_reward: -547.05
  survival_pct: 78.97
  global_health: 46.12
- step: 862208
  fire_reward: -946.72
  survival_pct: 76.35
  global_health: 43.84
- step: 863232
  fire_reward: -925.37
  survival_pct: 76.08
  global_health: 44.67
- step: 864256
  fire_reward: -1389.93
  survival_pct: 73.93
  global_health: 42.43
- step: 865280
  fire_reward: -1220.85
  survival_pct: 75.65
  global_health: 45.74
- step: 866304
  fire_reward: -467.93
  survival_pct: 79.51
  global_health: 45.97
- step: 867328
  fire_reward: -581.69
  survival_pct: 78.47
  global_health: 44.76
- step: 868352
  fire_reward: -757.12
  survival_pct: 77.63
  global_health: 44.74
- step: 869376
  fire_reward: -742.57
  survival_pct: 77.12
  global_health: 43.65
- step: 870400
  fire_reward: -899.79
  survival_pct: 76.81
  global_health: 44.8
- step: 871424
  fire_reward: -1138.01
  survival_pct: 75.0
  global_health: 43.56
- step: 872448
  fire_reward: -1236.05
  survival_pct: 74.37
  global_health: 43.34
- step: 873472
  fire_reward: -545.21
  survival_pct: 79.47
  global_health: 45.29
- step: 874496
  fire_reward: -1207.44
  survival_pct: 74.37
  global_health: 43.05
- step: 875520
  fire_reward: -722.61
  survival_pct: 77.73
  global_health: 45.12
- step: 876544
  fire_reward: -677.17
  survival_pct: 77.97
  global_health: 44.48
- step: 877568
  fire_reward: -1289.35
  survival_pct: 74.06
  global_health: 43.65
- step: 878592
  fire_reward: -526.96
  survival_pct: 78.6
  global_health: 44.39
- step: 879616
  fire_reward: -980.08
  survival_pct: 76.23
  global_health: 43.37
- step: 880640
  fire_reward: -679.42
  survival_pct: 78.6
  global_health: 45.02
- step: 881664
  fire_reward: -1269.98
  survival_pct: 74.26
  global_health: 42.59
- step: 882688
  fire_reward: -972.42
  survival_pct: 75.94
  global_health: 44.26
- step: 883712
  fire_reward: -860.23
  survival_pct: 77.17
  global_health: 45.25
- step: 884736
  fire_reward: -726.35
  survival_pct: 77.31
  global_health: 44.02
- step: 885760
  fire_reward: -660.84
  survival_pct: 77.94
  global_health: 45.34
- step: 886784
  fire_reward: -1051.04
  survival_pct: 75.8
  global_health: 44.44
- step: 887808
  fire_reward: -891.69
  survival_pct: 76.92
  global_health: 44.92
- step: 888832
  fire_reward: -223.83
  survival_pct: 81.19
  global_health: 45.84
- step: 889856
  fire_reward: -812.9
  survival_pct: 77.41
  global_health: 44.89
- step: 890880
  fire_reward: -1169.79
  survival_pct: 74.92
  global_health: 43.63
- step: 891904
  fire_reward: -584.93
  survival_pct: 78.63
  global_health: 45.72
- step: 892928
  fire_reward: -897.38
  survival_pct: 76.43
  global_health: 44.47
- step: 893952
  fire_reward: -962.18
  survival_pct: 76.23
  global_health: 44.76
- step: 894976
  fire_reward: -982.2
  survival_pct: 76.47
  global_health: 44.65
- step: 896000
  fire_reward: -809.48
  survival_pct: 77.33
  global_health: 44.63
- step: 897024
  fire_reward: -1159.42
  survival_pct: 74.93
  global_health: 43.24
- step: 898048
  fire_reward: -751.34
  survival_pct: 77.46
  global_health: 45.27
- step: 899072
  fire_reward: -1059.42
  survival_pct: 75.56
  global_health: 43.58
- step: 900096
  fire_reward: -984.46
  survival_pct: 75.76
  global_health: 44.73
- step: 901120
  fire_reward: -500.34
  survival_pct: 78.75
  global_health: 45.16
- step: 902144
  fire_reward: -1233.62
  survival_pct: 74.5
  global_health: 42.79
- step: 903168
  fire_reward: -1009.56
  survival_pct: 75.9
  global_health: 44.22
- step: 904192
  fire_reward: -1099.15
  survival_pct: 75.0
  global_health: 43.07
- step: 905216
  fire_reward: -1170.32
  survival_pct: 75.47
  global_health: 43.71
- step: 906240
  fire_reward: -845.71
  survival_pct: 76.75
  global_health: 43.92
- step: 907264
  fire_reward: -805.5
  survival_pct: 77.12
  global_health: 44.6
- step: 908288
  fire_reward: -713.65
  survival_pct: 77.14
  global_health: 43.62
- step: 909312
  fire_reward: -995.33
  survival_pct: 76.59
  global_health: 44.66
- step: 910336
  fire_reward: -333.55
  survival_pct: 79.65
  global_health: 44.35
- step: 911360
  fire_reward: -1164.55
  survival_pct: 75.3
  global_health: 44.18
- step: 912384
  fire_reward: -803.14
  survival_pct: 77.13
  global_health: 45.24
- step: 913408
  fire_reward: -847.82
  survival_pct: 77.12
  global_health: 44.68
- step: 914432
  fire_reward: -1308.87
  survival_pct: 74.24
  global_health: 43.37
- step: 915456
  fire_reward: -1166.95
  survival_pct: 74.44
  global_health: 43.24
- step: 916480
  fire_reward: -683.84
  survival_pct: 77.08
  global_health: 43.18
- step: 917504
  fire_reward: -1180.43
  survival_pct: 73.86
  global_health: 42.94
- step: 918528
  fire_reward: -754.08
  survival_pct: 78.42
  global_health: 46.28
- step: 919552
  fire_reward: -1219.12
  survival_pct: 73.94
  global_health: 42.69
- step: 920576
  fire_reward: -1171.75
  survival_pct: 74.51
  global_health: 42.81
- step: 921600
  fire_reward: -1155.92
  survival_pct: 75.77
  global_health: 44.55
- step: 922624
  fire_reward: -1080.58
  survival_pct: 75.79
  global_health: 43.95
- step: 923648
  fire_reward: -650.4
  survival_pct: 78.1
  global_health: 45.35
- step: 924672
  fire_reward: -814.71
  survival_pct: 77.29
  global_health: 44.05
- step: 925696
  fire_reward: -785.74
  survival_pct: 77.2
  global_health: 44.48
- step: 926720
  fire_reward: -1144.23
  survival_pct: 74.84
  global_health: 42.62
- step: 927744
  fire_reward: -675.7
  survival_pct: 77.72
  global_health: 44.8
- step: 928768
  fire_reward: -1075.12
  survival_pct: 75.56
  global_health: 43.82
- step: 929792
  fire_reward: -949.48
  survival_pct: 75.62
  global_health: 43.99
- step: 930816
  fire_reward: -929.45
  survival_pct: 76.6
  global_health: 44.31
- step: 931840
  fire_reward: -505.42
  survival_pct: 79.37
  global_health: 46.12
- step: 932864
  fire_reward: -787.03
  survival_pct: 77.35
  global_health: 45.27
- step: 933888
  fire_reward: -1395.05
  survival_pct: 74.24
  global_health: 44.33
- step: 934912
  fire_reward: -645.68
  survival_pct: 77.88
  global_health: 43.23
- step: 935936
  fire_reward: -1275.94
  survival_pct: 74.73
  global_health: 43.74
- step: 936960
  fire_reward: -833.51
  survival_pct: 76.59
  global_health: 44.59
- step: 937984
  fire_reward: -1384.95
  survival_pct: 73.12
  global_health: 42.35
- step: 939008
  fire_reward: -814.76
  survival_pct: 76.67
  global_health: 44.38
- step: 940032
  fire_reward: -964.58
  survival_pct: 75.83
  global_health: 44.14
- step: 941056
  fire_reward: -930.95
  survival_pct: 76.67
  global_health: 43.4
- step: 942080
  fire_reward: -972.3
  survival_pct: 76.11
  global_health: 44.58
- step: 943104
  fire_reward: -881.68
  survival_pct: 77.2
  global_health: 45.36
- step: 944128
  fire_reward: -780.18
  survival_pct: 77.1
  global_health: 44.43
- step: 945152
  fire_reward: -550.1
  survival_pct: 78.51
  global_health: 45.7
- step: 946176
  fire_reward: -773.81
  survival_pct: 77.36
  global_health: 44.66
- step: 947200
  fire_reward: -748.64
  survival_pct: 77.99
  global_health: 44.91
- step: 948224
  fire_reward: -808.77
  survival_pct: 77.25
  global_health: 44.99
- step: 949248
  fire_reward: -972.63
  survival_pct: 75.6
  global_health: 43.86
- step: 950272
  fire_reward: -731.04
  survival_pct: 77.92
  global_health: 45.08
- step: 951296
  fire_reward: -1071.07
  survival_pct: 74.88
  global_health: 43.18
- step: 952320
  fire_reward: -837.95
  survival_pct: 76.52
  global_health: 42.59
- step: 953344
  fire_reward: -1362.88
  survival_pct: 73.61
  global_health: 42.97
- step: 954368
  fire_reward: -997.31
  survival_pct: 76.42
  global_health: 45.16
- step: 955392
  fire_reward: -746.01
  survival_pct: 77.47
  global_health: 44.98
- step: 956416
  fire_reward: -779.48
  survival_pct: 76.96
  global_health: 43.81
- step: 957440
  fire_reward: -617.27
  survival_pct: 78.25
  global_health: 44.86
- step: 958464
  fire_reward: -891.02
  survival_pct: 76.93
  global_health: 44.49
- step: 959488
  fire_reward: -1063.7
  survival_pct: 75.0
  global_health: 43.35
- step: 960512
  fire_reward: -862.06
  survival_pct: 76.4
  global_health: 45.23
- step: 961536
  fire_reward: -1088.44
  survival_pct: 75.86
  global_health: 45.23
- step: 962560
  fire_reward: -1039.14
  survival_pct: 75.83
  global_health: 44.21
- step: 963584
  fire_reward: -985.54
  survival_pct: 75.93
  global_health: 43.86
- step: 964608
  fire_reward: -1172.76
  survival_pct: 74.62
  global_health: 43.23
- step: 965632
  fire_reward: -472.19
  survival_pct: 78.77
  global_health: 45.07
- step: 966656
  fire_reward: -803.59
  survival_pct: 76.75
  global_health: 43.69
- step: 967680
  fire_reward: -647.03
  survival_pct: 78.08
  global_health: 44.42
- step: 968704
  fire_reward: -581.16
  survival_pct: 78.86
  global_health: 45.96
- step: 969728
  fire_reward: -1187.32
  survival_pct: 74.13
  global_health: 43.11
- step: 970752
  fire_reward: -258.19
  survival_pct: 79.52
  global_health: 45.25
- step: 971776
  fire_reward: -1136.05
  survival_pct: 74.7
  global_health: 44.16
- step: 972800
  fire_reward: -1202.44
  survival_pct: 74.6
  global_health: 43.8
- step: 973824
  fire_reward: -774.73
  survival_pct: 77.12
  global_health: 44.25
- step: 974848
  fire_reward: -751.38
  survival_pct: 77.8
  global_health: 44.5
- step: 975872
  fire_reward: -969.37
  survival_pct: 76.29
  global_health: 43.79
- step: 976896
  fire_reward: -1240.47
  survival_pct: 74.2
  global_health: 43.48
- step: 977920
  fire_reward: -766.83
  survival_pct: 77.2
  global_health: 44.04
- step: 978944
  fire_reward: -1046.16
  survival_pct: 75.73
  global_health: 43.93
- step: 979968
  fire_reward: -1165.6
  survival_pct: 74.31
  global_health: 42.26
- step: 980992
  fire_reward: -889.31
  survival_pct: 76.67
  global_health: 44.48
- step: 982016
  fire_reward: -1090.98
  survival_pct: 75.36
  global_health: 44.08
- step: 983040
  fire_reward: -1120.67
  survival_pct: 75.08
  global_health: 44.23
- step: 984064
  fire_reward: -1270.38
  survival_pct: 74.1
  global_health: 43.0
- step: 985088
  fire_reward: -1031.7
  survival_pct: 75.56
  global_health: 44.13
- step: 986112
  fire_reward: -1079.95
  survival_pct: 75.42
  global_health: 43.54
- step: 987136
  fire_reward: -657.17
  survival_pct: 77.53
  global_health: 44.43
- step: 988160
  fire_reward: -765.97
  survival_pct: 77.0
  global_health: 44.81
- step: 989184
  fire_reward: -680.83
  survival_pct: 78.03
  global_health: 45.05
- step: 990208
  fire_reward: -720.29
  survival_pct: 77.37
  global_health: 44.08
- step: 991232
  fire_reward: -1073.66
  survival_pct: 75.8
  global_health: 43.16
- step: 992256
  fire_reward: -746.69
  survival_pct: 76.89
  global_health: 44.69
- step: 993280
  fire_reward: -977.46
  survival_pct: 76.14
  global_health: 44.42
- step: 994304
  fire_reward: -919.18
  survival_pct: 76.32
  global_health: 44.36
- step: 995328
  fire_reward: -996.59
  survival_pct: 76.35
  global_health: 44.97
- step: 996352
  fire_reward: -1013.27
  survival_pct: 75.83
  global_health: 44.66
- step: 997376
  fire_reward: -1032.99
  survival_pct: 75.63
  global_health: 44.47
- step: 998400
  fire_reward: -896.32
  survival_pct: 76.32
  global_health: 44.02
- step: 999424
  fire_reward: -1854.97
  survival_pct: 71.09
  global_health: 42.03
- step: 1000448
  fire_reward: -1104.19
  survival_pct: 75.35
  global_health: 43.52
- step: 1001472
  fire_reward: -1397.63
  survival_pct: 74.17
  global_health: 43.37
- step: 1002496
  fire_reward: -1230.74
  survival_pct: 74.84
  global_health: 43.29
- step: 1003520
  fire_reward: -611.86
  survival_pct: 77.65
  global_health: 44.89
- step: 1004544
  fire_reward: -707.79
  survival_pct: 77.83
  global_health: 45.64
- step: 1005568
  fire_reward: -1194.62
  survival_pct: 74.42
  global_health: 43.52
- step: 1006592
  fire_reward: -954.39
  survival_pct: 76.27
  global_health: 44.83
- step: 1007616
  fire_reward: -927.73
  survival_pct: 76.39
  global_health: 44.02
- step: 1008640
  fire_reward: -860.93
  survival_pct: 76.83
  global_health: 43.48
- step: 1009664
  fire_reward: -679.87
  survival_pct: 78.12
  global_health: 44.63
- step: 1010688
  fire_reward: -422.59
  survival_pct: 79.86
  global_health: 45.57
- step: 1011712
  fire_reward: -661.0
  survival_pct: 77.8
  global_health: 44.26
- step: 1012736
  fire_reward: -612.41
  survival_pct: 78.26
  global_health: 46.23
- step: 1013760
  fire_reward: -707.82
  survival_pct: 78.08
  global_health: 45.14
- step: 1014784
  fire_reward: -934.07
  survival_pct: 76.21
  global_health: 44.84
- step: 1015808
  fire_reward: -726.45
  survival_pct: 77.5
  global_health: 44.92
- step: 1016832
  fire_reward: -941.54
  survival_pct: 75.87
  global_health: 43.19
- step: 1017856
  fire_reward: -975.27
  survival_pct: 76.32
  global_health: 44.76
- step: 1018880
  fire_reward: -1024.76
  survival_pct: 74.93
  global_health: 42.61
- step: 1019904
  fire_reward: -925.99
  survival_pct: 76.0
  global_health: 44.36
- step: 1020928
  fire_reward: -503.26
  survival_pct: 79.37
  global_health: 45.6
- step: 1021952
  fire_reward: -682.12
  survival_pct: 77.99
  global_health: 45.23
- step: 1022976
  fire_reward: -1124.46
  survival_pct: 75.48
  global_health: 44.23
- step: 1024000
  fire_reward: -1094.37
  survival_pct: 74.93
  global_health: 44.44
- step: 1025024
  fire_reward: -1163.68
  survival_pct: 75.08
  global_health: 43.44
- step: 1026048
  fire_reward: -1447.52
  survival_pct: 73.53
  global_health: 43.06
- step: 1027072
  fire_reward: -1077.79
  survival_pct: 75.61
  global_health: 43.71
- step: 1028096
  fire_reward: -867.12
  survival_pct: 76.67
  global_health: 44.0
- step: 1029120
  fire_reward: -1238.16
  survival_pct: 74.69
  global_health: 44.57
- step: 1030144
  fire_reward: -683.61
  survival_pct: 77.9
  global_health: 45.9
- step: 1031168
  fire_reward: -917.18
  survival_pct: 76.37
  global_health: 44.97
- step: 1032192
  fire_reward: -722.56
  survival_pct: 77.64
  global_health: 44.6
- step: 1033216
  fire_reward: -1038.38
  survival_pct: 75.58
  global_health: 44.95
- step: 1034240
  fire_reward: -1089.09
  survival_pct: 75.76
  global_health: 44.22
- step: 1035264
  fire_reward: -793.64
  survival_pct: 77.17
  global_health: 45.04
- step: 1036288
  fire_reward: -886.27
  survival_pct: 76.59
  global_health: 44.43
- step: 1037312
  fire_reward: -1085.09
  survival_pct: 75.13
  global_health: 44.38
- step: 1038336
  fire_reward: -914.18
  survival_pct: 76.09
  global_health: 44.2
- step: 1039360
  fire_reward: -1027.41
  survival_pct: 75.46
  global_health: 42.79
- step: 1040384
  fire_reward: -1048.33
  survival_pct: 75.38
  global_health: 42.79
- step: 1041408
  fire_reward: -917.41
  survival_pct: 76.36
  global_health: 44.91
- step: 1042432
  fire_reward: -797.84
  survival_pct: 77.5
  global_health: 45.5
- step: 1043456
  fire_reward: -371.63
  survival_pct: 79.57
  global_health: 45.3
- step: 1044480
  fire_reward: -798.97
  survival_pct: 77.37
  global_health: 44.56
- step: 1045504
  fire_reward: -615.65
  survival_pct: 77.7
  global_health: 44.55
- step: 1046528
  fire_reward: -582.33
  survival_pct: 78.67
  global_health: 46.25
- step: 1047552
  fire_reward: -152.91
  survival_pct: 80.76
  global_health: 45.59
- step: 1048576
  fire_reward: -1092.95
  survival_pct: 75.35
  global_health: 43.89
- step: 1049600
  fire_reward: -493.48
  survival_pct: 79.44
  global_health: 45.63
- step: 1050624
  fire_reward: -878.91
  survival_pct: 76.74
  global_health: 43.93
- step: 1051648
  fire_reward: -652.96
  survival_pct: 77.97
  global_health: 44.4
- step: 1052672
  fire_reward: -855.95
  survival_pct: 77.12
  global_health: 44.56
- step: 1053696
  fire_reward: -1227.09
  survival_pct: 74.73
  global_health: 43.98
- step: 1054720
  fire_reward: -911.17
  survival_pct: 76.8
  global_health: 44.33
- step: 1055744
  fire_reward: -970.27
  survival_pct: 76.27
  global_health: 44.26
- step: 1056768
  fire_reward: -556.32
  survival_pct: 78.25
  global_health: 44.51
- step: 1057792
  fire_reward: -743.85
  survival_pct: 78.02
  global_health: 45.73
- step: 1058816
  fire_reward: -1237.95
  survival_pct: 74.44
  global_health: 42.59
- step: 1059840
  fire_reward: -604.8
  survival_pct: 78.33
  global_health: 45.38
- step: 1060864
  fire_reward: -1155.2
  survival_pct: 75.63
  global_health: 44.46
- step: 1061888
  fire_reward: -948.17
  survival_pct: 76.25
  global_health: 43.87
- step: 1062912
  fire_reward: -1008.84
  survival_pct: 75.65
  global_health: 42.64
- step: 1063936
  fire_reward: -1018.48
  survival_pct: 75.8
  global_health: 43.64
- step: 1064960
  fire_reward: -822.69
  survival_pct: 76.74
  global_health: 44.69
- step: 1065984
  fire_reward: -1316.18
  survival_pct: 74.0
  global_health: 43.74
- step: 1067008
  fire_reward: -941.33
  survival_pct: 76.67
  global_health: 43.89
- step: 1068032
  fire_reward: -1468.49
  survival_pct: 73.47
  global_health: 42.74
- step: 1069056
  fire_reward: -749.54
  survival_pct: 77.25
  global_health: 43.66
- step: 1070080
  fire_reward: -1130.04
  survival_pct: 75.36
  global_health: 44.19
- step: 1071104
  fire_reward: -1501.92
  survival_pct: 73.1
  global_health: 41.98
- step: 1072128
  fire_reward: -907.96
  survival_pct: 77.42
  global_health: 45.27
- step: 1073152
  fire_reward: -890.84
  survival_pct: 76.11
  global_health: 42.73
- step: 1074176
  fire_reward: -731.94
  survival_pct: 77.12
  global_health: 43.83
- step: 1075200
  fire_reward: -1073.62
  survival_pct: 75.9
  global_health: 44.12
- step: 1076224
  fire_reward: -1343.12
  survival_pct: 74.02
  global_health: 43.57
- step: 1077248
  fire_reward: -765.39
  survival_pct: 77.33
  global_health: 44.76
- step: 1078272
  fire_reward: -965.7
  survival_pct: 76.49
  global_health: 44.76
- step: 1079296
  fire_reward: -786.05
  survival_pct: 76.52
  global_health: 43.53
- step: 1080320
  fire_reward: -455.91
  survival_pct: 79.24
  global_health: 45.83
- step: 1081344
  fire_reward: -1552.64
  survival_pct: 72.05
  global_health: 41.79
- step: 1082368
  fire_reward: -919.74
  survival_pct: 76.67
  global_health: 44.8
- step: 1083392
  fire_reward: -369.64
  survival_pct: 79.8
  global_health: 45.4
- step: 1084416
  fire_reward: -1338.8
  survival_pct: 73.96
  global_health: 43.69
- step: 1085440
  fire_reward: -1513.08
  survival_pct: 72.95
  global_health: 44.26
- step: 1086464
  fire_reward: -957.07
  survival_pct: 76.67
  global_health: 44.69
- step: 1087488
  fire_reward: -679.89
  survival_pct: 78.19
  global_health: 44.81
- step: 1088512
  fire_reward: -1375.78
  survival_pct: 73.79
  global_health: 43.65
- step: 1089536
  fire_reward: -1238.01
  survival_pct: 74.55
  global_health: 43.6
- step: 1090560
  fire_reward: -729.12
  survival_pct: 77.5
  global_health: 44.89
- step: 1091584
  fire_reward: -855.58
  survival_pct: 76.86
  global_health: 44.7
- step: 1092608
  fire_reward: -1061.39
  survival_pct: 76.45
  global_health: 45.53
- step: 1093632
  fire_reward: -1161.1
  survival_pct: 74.81
  global_health: 43.97
- step: 1094656
  fire_reward: -778.77
  survival_pct: 77.17
  global_health: 43.33
- step: 1095680
  fire_reward: -805.69
  survival_pct: 77.29
  global_health: 45.65
- step: 1096704
  fire_reward: -936.85
  survival_pct: 76.11
  global_health: 43.34
- step: 1097728
  fire_reward: -1049.49
  survival_pct: 75.61
  global_health: 43.86
- step: 1098752
  fire_reward: -1192.72
  survival_pct: 74.47
  global_health: 43.66
- step: 1099776
  fire_reward: -996.13
  survival_pct: 75.8
  global_health: 43.8
- step: 1100800
  fire_reward: -865.68
  survival_pct: 76.55
  global_health: 44.09
- step: 1101824
  fire_reward: -552.17
  survival_pct: 78.41
  global_health: 44.62
- step: 1102848
  fire_reward: -1292.79
  survival_pct: 74.2
  global_health: 42.82
- step: 1103872
  fire_reward: -1016.84
  survival_pct: 75.56
  global_health: 43.62
- step: 1104896
  fire_reward: -1276.14
  survival_pct: 75.09
  global_health: 43.61
- step: 1105920
  fire_reward: -854.08
  survival_pct: 77.0
  global_health: 45.24
- step: 1106944
  fire_reward: -1072.21
  survival_pct: 75.65
  global_health: 44.04
- step: 1107968
  fire_reward: -1045.54
  survival_pct: 75.22
  global_health: 44.07
- step: 1108992
  fire_reward: -1100.5
  survival_pct: 75.29
  global_health: 43.86
- step: 1110016
  fire_reward: -1089.4
  survival_pct: 75.73
  global_health: 44.1
- step: 1111040
  fire_reward: -721.2
  survival_pct: 77.8
  global_health: 45.21
- step: 1112064
  fire_reward: -933.78
  survival_pct: 76.39
  global_health: 44.46
- step: 1113088
  fire_reward: -719.09
  survival_pct: 77.14
  global_health: 43.46
- step: 1114112
  fire_reward: -642.3
  survival_pct: 77.87
  global_health: 44.95
- step: 1115136
  fire_reward: -738.04
  survival_pct: 77.33
  global_health: 43.82
- step: 1116160
  fire_reward: -921.32
  survival_pct: 76.03
  global_health: 44.72
- step: 1117184
  fire_reward: -897.46
  survival_pct: 77.24
  global_health: 44.86
- step: 1118208
  fire_reward: -569.73
  survival_pct: 78.48
  global_health: 45.5
- step: 1119232
  fire_reward: -500.4
  survival_pct: 78.75
  global_health: 44.32
- step: 1120256
  fire_reward: -534.08
  survival_pct: 78.42
  global_health: 44.81
- step: 1121280
  fire_reward: -823.8
  survival_pct: 77.61
  global_health: 44.81
- step: 1122304
  fire_reward: -727.62
  survival_pct: 77.54
  global_health: 45.09
- step: 1123328
  fire_reward: -474.51
  survival_pct: 79.0
  global_health: 45.9
- step: 1124352
  fire_reward: -1091.53
  survival_pct: 75.26
  global_health: 44.08
- step: 1125376
  fire_reward: -544.96
  survival_pct: 78.54
  global_health: 45.42
- step: 1126400
  fire_reward: -948.23
  survival_pct: 76.38
  global_health: 44.37
- step: 1127424
  fire_reward: -563.66
  survival_pct: 78.77
  global_health: 45.2
- step: 1128448
  fire_reward: -1122.76
  survival_pct: 75.16
  global_health: 43.54
- step: 1129472
  fire_reward: -842.51
  survival_pct: 76.67
  global_health: 44.32
- step: 1130496
  fire_reward: -1052.14
  survival_pct: 75.67
  global_health: 43.98
- step: 1131520
  fire_reward: -627.8
  survival_pct: 78.25
  global_health: 44.53
- step: 1132544
  fire_reward: -453.8
  survival_pct: 79.32
  global_health: 45.98
- step: 1133568
  fire_reward: -837.0
  survival_pct: 77.06
  global_health: 44.58
- step: 1134592
  fire_reward: -697.34
  survival_pct: 77.33
  global_health: 44.28
- step: 1135616
  fire_reward: -727.76
  survival_pct: 77.37
  global_health: 44.63
- step: 1136640
  fire_reward: -684.75
  survival_pct: 77.38
  global_health: 43.96
- step: 1137664
  fire_reward: -557.36
  survival_pct: 78.17
  global_health: 45.06
- step: 1138688
  fire_reward: -1053.29
  survival_pct: 75.64
  global_health: 44.55
- step: 1139712
  fire_reward: -1110.12
  survival_pct: 75.28
  global_health: 43.84
- step: 1140736
  fire_reward: -1417.75
  survival_pct: 73.33
  global_health: 43.37
- step: 1141760
  fire_reward: -1252.23
  survival_pct: 74.8
  global_health: 43.66
- step: 1142784
  fire_reward: -819.1
  survival_pct: 77.42
  global_health: 44.98
- step: 1143808
  fire_reward: -1238.09
  survival_pct: 74.84
  global_health: 42.82
- step: 1144832
  fire_reward: -975.53
  survival_pct: 76.82
  global_health: 45.76
- step: 1145856
  fire_reward: -934.62
  survival_pct: 76.67
  global_health: 44.48
- step: 1146880
  fire_reward: -1048.67
  survival_pct: 75.36
  global_health: 44.0
- step: 1147904
  fire_reward: -877.42
  survival_pct: 76.45
  global_health: 44.46
- step: 1148928
  fire_reward: -957.38
  survival_pct: 76.18
  global_health: 44.44
- step: 1149952
  fire_reward: -1009.16
  survival_pct: 76.16
  global_health: 44.46
- step: 1150976
  fire_reward: -964.7
  survival_pct: 76.35
  global_health: 44.14
- step: 1152000
  fire_reward: -1304.67
  survival_pct: 73.81
  global_health: 42.73
- step: 1153024
  fire_reward: -1024.55
  survival_pct: 75.67
  global_health: 44.79
- step: 1154048
  fire_reward: -727.49
  survival_pct: 77.41
  global_health: 45.64
- step: 1155072
  fire_reward: -893.18
  survival_pct: 76.67
  global_health: 45.48
- step: 1156096
  fire_reward: -970.8
  survival_pct: 75.24
  global_health: 44.36
- step: 1157120
  fire_reward: -1193.29
  survival_pct: 74.79
  global_health: 42.88
- step: 1158144
  fire_reward: -1460.04
  survival_pct: 72.96
  global_health: 42.64
- step: 1159168
  fire_reward: -1037.08
  survival_pct: 75.61
  global_health: 44.55
- step: 1160192
  fire_reward: -588.43
  survival_pct: 78.33
  global_health: 44.97
- step: 1161216
  fire_reward: -1142.63
  survival_pct: 74.82
  global_health: 42.96
- step: 1162240
  fire_reward: -497.22
  survival_pct: 78.92
  global_health: 45.53
- step: 1163264
  fire_reward: -999.6
  survival_pct: 75.67
  global_health: 43.93
- step: 1164288
  fire_reward: -1002.59
  survival_pct: 76.06
  global_health: 45.32
- step: 1165312
  fire_reward: -851.34
  survival_pct: 76.74
  global_health: 43.63
- step: 1166336
  fire_reward: -784.9
  survival_pct: 76.48
  global_health: 44.04
- step: 1167360
  fire_reward: -1098.03
  survival_pct: 75.15
  global_health: 42.97
- step: 1168384
  fire_reward: -939.55
  survival_pct: 75.79
  global_health: 44.89
- step: 1169408
  fire_reward: -508.12
  survival_pct: 79.17
  global_health: 44.56
- step: 1170432
  fire_reward: -850.05
  survival_pct: 76.32
  global_health: 44.04
- step: 1171456
  fire_reward: -509.48
  survival_pct: 78.73
  global_health: 45.83
- step: 1172480
  fire_reward: -335.78
  survival_pct: 79.63
  global_health: 44.97
- step: 1173504
  fire_reward: -805.35
  survival_pct: 76.92
  global_health: 44.94
- step: 1174528
  fire_reward: -670.99
  survival_pct: 77.83
  global_health: 45.04
- step: 1175552
  fire_reward: -791.93
  survival_pct: 76.8
  global_health: 43.54
- step: 1176576
  fire_reward: -566.39
  survival_pct: 78.6
  global_health: 45.72
- step: 1177600
  fire_reward: -1243.68
  survival_pct: 74.0
  global_health: 42.73
- step: 1178624
  fire_reward: -505.73
  survival_pct: 77.75
  global_health: 43.64
- step: 1179648
  fire_reward: -641.22
  survival_pct: 78.51
  global_health: 45.59
- step: 1180672
  fire_reward: -740.95
  survival_pct: 77.94
  global_health: 45.43
- step: 1181696
  fire_reward: -1278.57
  survival_pct: 73.97
  global_health: 42.51
- step: 1182720
  fire_reward: -1106.44
  survival_pct: 75.4
  global_health: 43.68
- step: 1183744
  fire_reward: -342.28
  survival_pct: 79.93
  global_health: 45.99
- step: 1184768
  fire_reward: -919.53
  survival_pct: 76.67
  global_health: 43.84
- step: 1185792
  fire_reward: -748.36
  survival_pct: 77.41
  global_health: 43.94
- step: 1186816
  fire_reward: -762.72
  survival_pct: 76.85
  global_health: 44.61
- step: 1187840
  fire_reward: -952.02
  survival_pct: 76.19
  global_health: 44.68
- step: 1188864
  fire_reward: -354.31
  survival_pct: 79.92
  global_health: 46.06
- step: 1189888
  fire_reward: -1057.85
  survival_pct: 75.83
  global_health: 45.46
- step: 1190912
  fire_reward: -861.71
  survival_pct: 76.99
  global_health: 44.21
- step: 1191936
  fire_reward: -865.75
  survival_pct: 76.67
  global_health: 44.63
- step: 1192960
  fire_reward: -544.36
  survival_pct: 78.67
  global_health: 45.39
- step: 1193984
  fire_reward: -781.46
  survival_pct: 77.36
  global_health: 44.42
- step: 1195008
  fire_reward: -789.77
  survival_pct: 76.46
  global_health: 44.16
- step: 1196032
  fire_reward: -1000.58
  survival_pct: 75.9
  global_health: 43.99
- step: 1197056
  fire_reward: -1059.52
  survival_pct: 76.0
  global_health: 44.56
- step: 1198080
  fire_reward: -838.63
  survival_pct: 76.36
  global_health: 43.79
- step: 1199104
  fire_reward: -1089.74
  survival_pct: 74.71
  global_health: 42.96
- step: 1200128
  fire_reward: -1056.5
  survival_pct: 75.33
  global_health: 43.05
- step: 1201152
  fire_reward: -740.42
  survival_pct: 77.05
  global_health: 44.08
- step: 1202176
  fire_reward: -936.06
  survival_pct: 76.38
  global_health: 43.67
- step: 1203200
  fire_reward: -519.06
  survival_pct: 78.73
  global_health: 45.19
- step: 1204224
  fire_reward: -1049.49
  survival_pct: 75.4
  global_health: 43.55
- step: 1205248
  fire_reward: -724.74
  survival_pct: 77.47
  global_health: 44.78
- step: 1206272
  fire_reward: -906.35
  survival_pct: 76.29
  global_health: 44.66
- step: 1207296
  fire_reward: -1180.74
  survival_pct: 75.3
  global_health: 44.39
- step: 1208320
  fire_reward: -492.0
  survival_pct: 78.75
  global_health: 45.02
- step: 1209344
  fire_reward: -921.78
  survival_pct: 76.2
  global_health: 44.59
- step: 1210368
  fire_reward: -580.01
  survival_pct: 78.48
  global_health: 45.56
- step: 1211392
  fire_reward: -408.14
  survival_pct: 79.27
  global_health: 45.18
- step: 1212416
  fire_reward: -1158.77
  survival_pct: 74.87
  global_health: 44.52
- step: 1213440
  fire_reward: -1224.18
  survival_pct: 73.91
  global_health: 43.81
- step: 1214464
  fire_reward: -957.85
  survival_pct: 76.43
  global_health: 44.19
- step: 1215488
  fire_reward: -986.61
  survival_pct: 76.58
  global_health: 44.03
- step: 1216512
  fire_reward: -1304.33
  survival_pct: 73.99
  global_health: 43.08
- step: 1217536
  fire_reward: -1153.99
  survival_pct: 75.48
  global_health: 45.18
- step: 1218560
  fire_reward: -793.78
  survival_pct: 77.13
  global_health: 44.4
- step: 1219584
  fire_reward: -1199.2
  survival_pct: 74.67
  global_health: 43.39
- step: 1220608
  fire_reward: -695.1
  survival_pct: 78.19
  global_health: 45.6
- step: 1221632
  fire_reward: -920.39
  survival_pct: 76.29
  global_health: 43.47
- step: 1222656
  fire_reward: -767.28
  survival_pct: 77.12
  global_health: 44.44
- step: 1223680
  fire_reward: -1070.25
  survival_pct: 75.83
  global_health: 44.47
- step: 1224704
  fire_reward: -725.19
  survival_pct: 77.01
  global_health: 44.21
- step: 1225728
  fire_reward: -992.13
  survival_pct: 75.47
  global_health: 43.24
- step: 1226752
  fire_reward: -1199.43
  survival_pct: 74.73
  global_health: 43.93
- step: 1227776
  fire_reward: -1090.0
  survival_pct: 74.81
  global_health: 43.49
- step: 1228800
  fire_reward: -1324.29
  survival_pct: 74.42
  global_health: 44.19
- step: 1229824
  fire_reward: -1170.38
  survival_pct: 75.42
  global_health: 43.12
- step: 1230848
  fire_reward: -545.88
  survival_pct: 78.26
  global_health: 44.61
- step: 1231872
  fire_reward: -1244.96
  survival_pct: 74.67
  global_health: 44.53
- step: 1232896
  fire_reward: -1241.02
  survival_pct: 75.18
  global_health: 44.59
- step: 1233920
  fire_reward: -241.22
  survival_pct: 80.4
  global_health: 45.3
- step: 1234944
  fire_reward: -783.6
  survival_pct: 76.4
  global_health: 43.61
- step: 1235968
  fire_reward: -1046.62
  survival_pct: 75.56
  global_health: 44.17
- step: 1236992
  fire_reward: -1134.75
  survival_pct: 74.93
  global_health: 44.4
- step: 1238016
  fire_reward: -1068.97
  survival_pct: 75.27
  global_health: 43.59
- step: 1239040
  fire_reward: -888.53
  survival_pct: 76.87
  global_health: 44.29
- step: 1240064
  fire_reward: -720.9
  survival_pct: 77.2
  global_health: 43.52
- step: 1241088
  fire_reward: -874.61
  survival_pct: 76.81
  global_health: 43.89
- step: 1242112
  fire_reward: -624.88
  survival_pct: 78.56
  global_health: 45.65
- step: 1243136
  fire_reward: -600.98
  survival_pct: 78.26
  global_health: 44.24
- step: 1244160
  fire_reward: -905.99
  survival_pct: 76.23
  global_health: 43.95
- step: 1245184
  fire_reward: -910.35
  survival_pct: 76.81
  global_health: 44.89
- step: 1246208
  fire_reward: -696.61
  survival_pct: 77.35
  global_health: 44.32
- step: 1247232
  fire_reward: -1270.23
  survival_pct: 74.29
  global_health: 44.08
- step: 1248256
  fire_reward: -1049.7
  survival_pct: 75.47
  global_health: 44.42
- step: 1249280
  fire_reward: -1464.22
  survival_pct: 72.95
  global_health: 44.02
- step: 1250304
  fire_reward: -850.46
  survival_pct: 77.02
  global_health: 45.16
- step: 1251328
  fire_reward: -1215.34
  survival_pct: 74.44
  global_health: 43.74
- step: 1252352
  fire_reward: -1057.88
  survival_pct: 75.51
  global_health: 42.7
- step: 1253376
  fire_reward: -754.94
  survival_pct: 77.5
  global_health: 44.84
- step: 1254400
  fire_reward: -1177.42
  survival_pct: 75.3
  global_health: 43.61
- step: 1255424
  fire_reward: -837.83
  survival_pct: 76.16
  global_health: 43.67
- step: 1256448
  fire_reward: -1111.53
  survival_pct: 74.81
  global_health: 43.63
- step: 1257472
  fire_reward: -1230.29
  survival_pct: 74.49
  global_health: 43.49
- step: 1258496
  fire_reward: -1173.52
  survival_pct: 74.86
  global_health: 43.92
- step: 1259520
  fire_reward: -1068.7
  survival_pct: 75.61
  global_health: 43.45
- step: 1260544
  fire_reward: -722.23
  survival_pct: 78.1
  global_health: 44.35
- step: 1261568
  fire_reward: -630.24
  survival_pct: 78.25
  global_health: 45.67
- step: 1262592
  fire_reward: -715.86
  survival_pct: 77.64
  global_health: 44.76
- step: 1263616
  fire_reward: -889.67
  survival_pct: 76.67
  global_health: 44.8
- step: 1264640
  fire_reward: -1280.39
  survival_pct: 74.17
  global_health: 44.31
- step: 1265664
  fire_reward: -706.22
  survival_pct: 77.68
  global_health: 44.75
- step: 1266688
  fire_reward: -785.98
  survival_pct: 76.8
  global_health: 44.37
- step: 1267712
  fire_reward: -1112.9
  survival_pct: 75.36
  global_health: 44.14
- step: 1268736
  fire_reward: -680.43
  survival_pct: 78.19
  global_health: 44.69
- step: 1269760
  fire_reward: -622.29
  survival_pct: 78.12
  global_health: 45.17
- step: 1270784
  fire_reward: -792.9
  survival_pct: 76.9
  global_health: 45.33
- step: 1271808
  fire_reward: -1258.14
  survival_pct: 74.37
  global_health: 43.38
- step: 1272832
  fire_reward: -901.67
  survival_pct: 76.32
  global_health: 44.0
- step: 1273856
  fire_reward: -786.93
  survival_pct: 76.75
  global_health: 44.0
- step: 1274880
  fire_reward: -532.23
  survival_pct: 79.06
  global_health: 46.85
- step: 1275904
  fire_reward: -734.02
  survival_pct: 77.2
  global_health: 44.63
- step: 1276928
  fire_reward: -1069.73
  survival_pct: 75.71
  global_health: 44.19
- step: 1277952
  fire_reward: -518.57
  survival_pct: 78.65
  global_health: 44.82
- step: 1278976
  fire_reward: -826.96
  survival_pct: 76.67
  global_health: 44.04
- step: 1280000
  fire_reward: -1245.52
  survival_pct: 74.03
  global_health: 43.16
- step: 1281024
  fire_reward: -848.14
  survival_pct: 76.48
  global_health: 43.89
- step: 1282048
  fire_reward: -975.97
  survival_pct: 76.14
  global_health: 44.69
- step: 1283072
  fire_reward: -769.15
  survival_pct: 77.12
  global_health: 44.23
- step: 1284096
  fire_reward: -783.29
  survival_pct: 77.17
  global_health: 45.16
- step: 1285120
  fire_reward: -314.66
  survival_pct: 80.33
  global_health: 46.62
- step: 1286144
  fire_reward: -721.55
  survival_pct: 78.06
  global_health: 45.21
- step: 1287168
  fire_reward: -849.17
  survival_pct: 77.42
  global_health: 46.2
- step: 1288192
  fire_reward: -820.05
  survival_pct: 77.2
  global_health: 44.59
- step: 1289216
  fire_reward: -869.5
  survival_pct: 77.15
  global_health: 45.35
- step: 1290240
  fire_reward: -545.64
  survival_pct: 78.86
  global_health: 45.53
- step: 1291264
  fire_reward: -643.34
  survival_pct: 78.19
  global_health: 44.58
- step: 1292288
  fire_reward: -913.91
  survival_pct: 76.67
  global_health: 44.93
- step: 1293312
  fire_reward: -842.1
  survival_pct: 77.32
  global_health: 45.25
- step: 1294336
  fire_reward: -846.46
  survival_pct: 77.16
  global_health: 44.62
- step: 1295360
  fire_reward: -1263.86
  survival_pct: 74.32
  global_health: 43.39
- step: 1296384
  fire_reward: -1118.89
  survival_pct: 74.57
  global_health: 43.17
- step: 1297408
  fire_reward: -856.07
  survival_pct: 77.38
  global_health: 46.66
- step: 1298432
  fire_reward: -662.65
  survival_pct: 78.82
  global_health: 45.86
- step: 1299456
  fire_reward: -1261.68
  survival_pct: 74.4
  global_health: 43.23
- step: 1300480
  fire_reward: -519.9
  survival_pct: 79.7
  global_health: 45.73
- step: 1301504
  fire_reward: -606.21
  survival_pct: 78.4
  global_health: 44.32
- step: 1302528
  fire_reward: -892.54
  survival_pct: 77.0
  global_health: 45.38
- step: 1303552
  fire_reward: -485.1
  survival_pct: 79.92
  global_health: 46.22
- step: 1304576
  fire_reward: -749.62
  survival_pct: 77.78
  global_health: 44.94
- step: 1305600
  fire_reward: -922.63
  survival_pct: 76.75
  global_health: 44.47
- step: 1306624
  fire_reward: -777.55
  survival_pct: 78.27
  global_health: 46.04
- step: 1307648
  fire_reward: -677.43
  survival_pct: 77.8
  global_health: 44.95
- step: 1308672
  fire_reward: -1070.02
  survival_pct: 75.42
  global_health: 43.68
- step: 1309696
  fire_reward: -812.98
  survival_pct: 77.54
  global_health: 44.51
- step: 1310720
  fire_reward: -486.37
  survival_pct: 79.1
  global_health: 45.05
- step: 1311744
  fire_reward: -681.52
  survival_pct: 78.1
  global_health: 44.69
- step: 1312768
  fire_reward: -1003.48
  survival_pct: 75.63
  global_health: 44.13
- step: 1313792
  fire_reward: -1078.67
  survival_pct: 75.6
  global_health: 44.52
- step: 1314816
  fire_reward: -962.7
  survival_pct: 76.67
  global_health: 44.67
- step: 1315840
  fire_reward: -728.11
  survival_pct: 77.64
  global_health: 45.18
- step: 1316864
  fire_reward: -767.23
  survival_pct: 77.67
  global_health: 45.0
- step: 1317888
  fire_reward: -1145.0
  survival_pct: 75.19
  global_health: 44.05
- step: 1318912
  fire_reward: -866.27
  survival_pct: 76.04
  global_health: 43.7
- step: 1319936
  fire_reward: -809.16
  survival_pct: 77.27
  global_health: 44.83
- step: 1320960
  fire_reward: -530.41
  survival_pct: 79.02
  global_health: 45.79
- step: 1321984
  fire_reward: -578.31
  survival_pct: 78.4
  global_health: 45.06
- step: 1323008
  fire_reward: -900.83
  survival_pct: 75.99
  global_health: 44.23
- step: 1324032
  fire_reward: -981.76
  survival_pct: 76.04
  global_health: 43.81
- step: 1325056
  fire_reward: -1309.1
  survival_pct: 74.17
  global_health: 43.19
- step: 1326080
  fire_reward: -1171.26
  survival_pct: 75.27
  global_health: 44.03
- step: 1327104
  fire_reward: -673.86
  survival_pct: 78.47
  global_health: 44.95
- step: 1328128
  fire_reward: -859.78
  survival_pct: 77.3
  global_health: 44.38
- step: 1329152
  fire_reward: -1189.55
  survival_pct: 74.17
  global_health: 42.85
- step: 1330176
  fire_reward: -485.4
  survival_pct: 78.86
  global_health: 44.57
- step: 1331200
  fire_reward: -821.76
  survival_pct: 77.03
  global_health: 45.15
- step: 1332224
  fire_reward: -478.71
  survival_pct: 79.2
  global_health: 44.86
- step: 1333248
  fire_reward: -1064.87
  survival_pct: 75.98
  global_health: 44.05
- step: 1334272
  fire_reward: -1117.16
  survival_pct: 75.58
  global_health: 44.4
- step: 1335296
  fire_reward: -787.53
  survival_pct: 77.33
  global_health: 45.29
- step: 1336320
  fire_reward: -802.72
  survival_pct: 77.01
  global_health: 45.02
- step: 1337344
  fire_reward: -691.47
  survival_pct: 77.93
  global_health: 44.64
- step: 1338368
  fire_reward: -862.05
  survival_pct: 76.49
  global_health: 44.64
- step: 1339392
  fire_reward: -987.23
  survival_pct: 75.56
  global_health: 43.94
- step: 1340416
  fire_reward: -1184.9
  survival_pct: 74.92
  global_health: 44.39
- step: 1341440
  fire_reward: -1178.55
  survival_pct: 75.4
  global_health: 44.19
- step: 1342464
  fire_reward: -958.4
  survival_pct: 75.73
  global_health: 44.05
- step: 1343488
  fire_reward: -991.17
  survival_pct: 76.21
  global_health: 44.0
- step: 1344512
  fire_reward: -812.36
  survival_pct: 77.27
  global_health: 44.89
- step: 1345536
  fire_reward: -1181.84
  survival_pct: 75.36
  global_health: 44.95
- step: 1346560
  fire_reward: -1134.65
  survival_pct: 75.21
  global_health: 43.35
- step: 1347584
  fire_reward: -609.66
  survival_pct: 78.17
  global_health: 44.69
- step: 1348608
  fire_reward: -988.17
  survival_pct: 76.44
  global_health: 45.57
- step: 1349632
  fire_reward: -313.9
  survival_pct: 80.36
  global_health: 45.88
- step: 1350656
  fire_reward: -879.64
  survival_pct: 76.6
  global_health: 43.74
- step: 1351680
  fire_reward: -677.41
  survival_pct: 78.1
  global_health: 43.8
- step: 1352704
  fire_reward: -814.46
  survival_pct: 77.2
  global_health: 46.09
- step: 1353728
  fire_reward: -720.15
  survival_pct: 77.85
  global_health: 45.28
- step: 1354752
  fire_reward: -933.49
  survival_pct: 76.67
  global_health: 44.44
- step: 1355776
  fire_reward: -1034.91
  survival_pct: 75.18
  global_health: 44.04
- step: 1356800
  fire_reward: -677.64
  survival_pct: 77.72
  global_health: 45.08
- step: 1357824
  fire_reward: -606.39
  survival_pct: 78.14
  global_health: 44.69
- step: 1358848
  fire_reward: -890.27
  survival_pct: 76.39
  global_health: 44.22
- step: 1359872
  fire_reward: -906.58
  survival_pct: 76.32
  global_health: 44.32
- step: 1360896
  fire_reward: -529.43
  survival_pct: 78.81
  global_health: 44.81
- step: 1361920
  fire_reward: -914.31
  survival_pct: 76.92
  global_health: 44.84
- step: 1362944
  fire_reward: -1018.02
  survival_pct: 76.35
  global_health: 45.33
- step: 1363968
  fire_reward: -768.6
  survival_pct: 77.08
  global_health: 44.17
- step: 1364992
  fire_reward: -370.77
  survival_pct: 79.65
  global_health: 45.74
- step: 1366016
  fire_reward: -827.76
  survival_pct: 77.25
  global_health: 45.57
- step: 1367040
  fire_reward: -824.72
  survival_pct: 77.22
  global_health: 44.91
- step: 1368064
  fire_reward: -820.94
  survival_pct: 77.05
  global_health: 44.76
- step: 1369088
  fire_reward: -487.92
  survival_pct: 79.17
  global_health: 45.49
- step: 1370112
  fire_reward: -654.7
  survival_pct: 78.33
  global_health: 45.37
- step: 1371136
  fire_reward: -1050.05
  survival_pct: 75.79
  global_health: 43.56
- step: 1372160
  fire_reward: -856.13
  survival_pct: 76.03
  global_health: 42.59
- step: 1373184
  fire_reward: -897.82
  survival_pct: 76.67
  global_health: 44.19
- step: 1374208
  fire_reward: -1173.93
  survival_pct: 75.0
  global_health: 43.21
- step: 1375232
  fire_reward: -712.06
  survival_pct: 77.5
  global_health: 45.04
- step: 1376256
  fire_reward: -351.89
  survival_pct: 79.32
  global_health: 45.5
- step: 1377280
  fire_reward: -1174.73
  survival_pct: 74.93
  global_health: 43.28
- step: 1378304
  fire_reward: -777.7
  survival_pct: 76.74
  global_health: 43.75
- step: 1379328
  fire_reward: -971.45
  survival_pct: 75.98
  global_health: 44.04
- step: 1380352
  fire_reward: -341.65
  survival_pct: 79.84
  global_health: 45.92
- step: 1381376
  fire_reward: -1024.75
  survival_pct: 75.36
  global_health: 42.93
- step: 1382400
  fire_reward: -873.08
  survival_pct: 77.32
  global_health: 45.5
- step: 1383424
  fire_reward: -1332.82
  survival_pct: 74.42
  global_health: 43.72
- step: 1384448
  fire_reward: -768.55
  survival_pct: 77.57
  global_health: 44.63
- step: 1385472
  fire_reward: -732.48
  survival_pct: 77.83
  global_health: 44.86
- step: 1386496
  fire_reward: -1190.51
  survival_pct: 74.68
  global_health: 43.63
- step: 1387520
  fire_reward: -829.19
  survival_pct: 77.54
  global_health: 45.88
- step: 1388544
  fire_reward: -822.32
  survival_pct: 76.96
  global_health: 45.16
- step: 1389568
  fire_reward: -631.04
  survival_pct: 78.15
  global_health: 44.31
- step: 1390592
  fire_reward: -1171.99
  survival_pct: 74.47
  global_health: 42.75
- step: 1391616
  fire_reward: -1201.77
  survival_pct: 74.93
  global_health: 43.09
- step: 1392640
  fire_reward: -1136.64
  survival_pct: 75.32
  global_health: 44.03
- step: 1393664
  fire_reward: -967.94
  survival_pct: 75.7
  global_health: 44.08
- step: 1394688
  fire_reward: -955.33
  survival_pct: 76.27
  global_health: 43.91
- step: 1395712
  fire_reward: -537.45
  survival_pct: 79.39
  global_health: 47.02
- step: 1396736
  fire_reward: -502.86
  survival_pct: 78.93
  global_health: 45.64
- step: 1397760
  fire_reward: -684.59
  survival_pct: 77.58
  global_health: 46.11
- step: 1398784
  fire_reward: -1411.89
  survival_pct: 72.7
  global_health: 41.94
- step: 1399808
  fire_reward: -1225.54
  survival_pct: 74.55
  global_health: 42.95
- step: 1400832
  fire_reward: -315.79
  survival_pct: 79.86
  global_health: 46.06
- step: 1401856
  fire_reward: -1045.11
  survival_pct: 75.44
  global_health: 43.37
- step: 1402880
  fire_reward: -767.05
  survival_pct: 77.43
  global_health: 45.26
- step: 1403904
  fire_reward: -521.77
  survival_pct: 78.78
  global_health: 44.79
- step: 1404928
  fire_reward: -1061.06
  survival_pct: 75.98
  global_health: 44.46
- step: 1405952
  fire_reward: -225.86
  survival_pct: 80.93
  global_health: 46.25
- step: 1406976
  fire_reward: -923.81
  survival_pct: 76.4
  global_health: 43.28
- step: 1408000
  fire_reward: -904.2
  survival_pct: 76.11
  global_health: 44.74
- step: 1409024
  fire_reward: -910.34
  survival_pct: 76.35
  global_health: 44.44
- step: 1410048
  fire_reward: -784.68
  survival_pct: 77.25
  global_health: 45.57
- step: 1411072
  fire_reward: -889.45
  survival_pct: 76.53
  global_health: 44.36
- step: 1412096
  fire_reward: -899.27
  survival_pct: 76.81
  global_health: 44.27
- step: 1413120
  fire_reward: -1093.63
  survival_pct: 75.21
  global_health: 44.45
- step: 1414144
  fire_reward: -895.33
  survival_pct: 76.67
  global_health: 44.83
- step: 1415168
  fire_reward: -791.97
  survival_pct: 77.54
  global_health: 45.19
- step: 1416192
  fire_reward: -936.05
  survival_pct: 76.38
  global_health: 44.37
- step: 1417216
  fire_reward: -719.61
  survival_pct: 77.73
  global_health: 44.74
- step: 1418240
  fire_reward: -956.68
  survival_pct: 76.52
  global_health: 45.05
- step: 1419264
  fire_reward: -894.02
  survival_pct: 76.6
  global_health: 43.92
- step: 1420288
  fire_reward: -714.76
  survival_pct: 77.75
  global_health: 44.12
- step: 1421312
  fire_reward: -572.09
  survival_pct: 77.53
  global_health: 44.06
- step: 1422336
  fire_reward: -977.0
  survival_pct: 76.3
  global_health: 43.66
- step: 1423360
  fire_reward: -793.79
  survival_pct: 77.04
  global_health: 43.78
- step: 1424384
  fire_reward: -602.04
  survival_pct: 78.26
  global_health: 46.06
- step: 1425408
  fire_reward: -1144.62
  survival_pct: 74.94
  global_health: 45.03
- step: 1426432
  fire_reward: -1485.88
  survival_pct: 73.41
  global_health: 43.16
- step: 1427456
  fire_reward: -830.71
  survival_pct: 76.88
  global_health: 44.34
- step: 1428480
  fire_reward: -778.07
  survival_pct: 77.35
  global_health: 44.78
- step: 1429504
  fire_reward: -984.34
  survival_pct: 75.21
  global_health: 42.69
- step: 1430528
  fire_reward: -513.65
  survival_pct: 78.49
  global_health: 45.1
- step: 1431552
  fire_reward: -1116.68
  survival_pct: 74.2
  global_health: 42.78
- step: 1432576
  fire_reward: -758.62
  survival_pct: 77.71
  global_health: 45.52
- step: 1433600
  fire_reward: -578.45
  survival_pct: 78.19
  global_health: 45.04
- step: 1434624
  fire_reward: -711.62
  survival_pct: 78.07
  global_health: 45.61
- step: 1435648
  fire_reward: -703.21
  survival_pct: 77.8
  global_health: 45.34
- step: 1436672
  fire_reward: -795.29
  survival_pct: 77.3
  global_health: 44.12
- step: 1437696
  fire_reward: -954.47
  survival_pct: 75.9
  global_health: 44.94
- step: 1438720
  fire_reward: -560.09
  survival_pct: 78.58
  global_health: 45.69
- step: 1439744
  fire_reward: -247.83
  survival_pct: 80.58
  global_health: 46.07
- step: 1440768
  fire_reward: -878.08
  survival_pct: 76.83
  global_health: 44.71
- step: 1441792
  fire_reward: -563.52
  survival_pct: 78.59
  global_health: 45.37
- step: 1442816
  fire_reward: -700.23
  survival_pct: 77.64
  global_health: 44.81
- step: 1443840
  fire_reward: -979.19
  survival_pct: 75.91
  global_health: 43.84
- step: 1444864
  fire_reward: -787.34
  survival_pct: 77.3
  global_health: 44.03
- step: 1445888
  fire_reward: -752.49
  survival_pct: 77.47
  global_health: 45.3
- step: 1446912
  fire_reward: -621.35
  survival_pct: 78.07
  global_health: 43.96
- step: 1447936
  fire_reward: -999.14
  survival_pct: 75.91
  global_health: 44.73
- step: 1448960
  fire_reward: -1307.75
  survival_pct: 74.71
  global_health: 45.04
- step: 1449984
  fire_reward: -349.51
  survival_pct: 79.49
  global_health: 44.8
- step: 1451008
  fire_reward: -411.4
  survival_pct: 78.94
  global_health: 46.1
- step: 1452032
  fire_reward: -987.15
  survival_pct: 76.08
  global_health: 43.99
- step: 1453056
  fire_reward: -701.38
  survival_pct: 77.57
  global_health: 44.0
- step: 1454080
  fire_reward: -1020.02
  survival_pct: 75.58
  global_health: 43.71
- step: 1455104
  fire_reward: -620.1
  survival_pct: 77.92
  global_health: 45.05
- step: 1456128
  fire_reward: -1167.99
  survival_pct: 74.67
  global_health: 43.5
- step: 1457152
  fire_reward: -987.52
  survival_pct: 75.97
  global_health: 44.17
- step: 1458176
  fire_reward: -545.66
  survival_pct: 79.17
  global_health: 45.57
- step: 1459200
  fire_reward: -1021.8
  survival_pct: 75.8
  global_health: 44.94
- step: 1460224
  fire_reward: -608.3
  survival_pct: 77.78
  global_health: 44.02
- step: 1461248
  fire_reward: -629.17
  survival_pct: 78.68
  global_health: 45.37
- step: 1462272
  fire_reward: -747.75
  survival_pct: 77.88
  global_health: 45.36
- step: 1463296
  fire_reward: -940.52
  survival_pct: 76.5
  global_health: 44.78
- step: 1464320
  fire_reward: -941.31
  survival_pct: 76.01
  global_health: 43.68
- step: 1465344
  fire_reward: -675.85
  survival_pct: 77.75
  global_health: 43.74
- step: 1466368
  fire_reward: -611.28
  survival_pct: 78.82
  global_health: 45.43
- step: 1467392
  fire_reward: -615.28
  survival_pct: 78.53
  global_health: 43.73
- step: 1468416
  fire_reward: -1463.33
  survival_pct: 73.58
  global_health: 42.71
- step: 1469440
  fire_reward: -955.91
  survival_pct: 76.4
  global_health: 44.48
- step: 1470464
  fire_reward: -1080.92
  survival_pct: 75.56
  global_health: 45.35
- step: 1471488
  fire_reward: -1243.18
  survival_pct: 74.42
  global_health: 43.28
- step: 1472512
  fire_reward: -859.14
  survival_pct: 76.6
  global_health: 44.84
- step: 1473536
  fire_reward: -742.18
  survival_pct: 77.73
  global_health: 45.28
- step: 1474560
  fire_reward: -1189.12
  survival_pct: 75.27
  global_health: 43.92
- step: 1475584
  fire_reward: -994.44
  survival_pct: 76.09
  global_health: 44.83
- step: 1476608
  fire_reward: -1135.18
  survival_pct: 74.68
  global_health: 44.48
- step: 1477632
  fire_reward: -654.19
  survival_pct: 77.83
  global_health: 43.97
- step: 1478656
  fire_reward: -965.39
  survival_pct: 76.41
  global_health: 44.9
- step: 1479680
  fire_reward: -380.3
  survival_pct: 79.62
  global_health: 44.92
- step: 1480704
  fire_reward: -941.93
  survival_pct: 75.76
  global_health: 44.11
- step: 1481728
  fire_reward: -1204.03
  survival_pct: 75.0
  global_health: 44.48
- step: 1482752
  fire_reward: -980.84
  survival_pct: 76.04
  global_health: 43.3
- step: 1483776
  fire_reward: -720.14
  survival_pct: 77.57
  global_health: 44.18
- step: 1484800
  fire_reward: -708.27
  survival_pct: 78.02
  global_health: 45.54
- step: 1485824
  fire_reward: -845.47
  survival_pct: 76.6
  global_health: 45.04
- step: 1486848
  fire_reward: -829.62
  survival_pct: 76.28
  global_health: 43.61
- step: 1487872
  fire_reward: -660.24
  survival_pct: 77.6
  global_health: 44.6
- step: 1488896
  fire_reward: -738.57
  survival_pct: 78.04
  global_health: 46.2
- step: 1489920
  fire_reward: 99.78
  survival_pct: 82.92
  global_health: 45.99
- step: 1490944
  fire_reward: -821.36
  survival_pct: 76.67
  global_health: 44.34
- step: 1491968
  fire_reward: -1068.24
  survival_pct: 75.58
  global_health: 44.04
- step: 1492992
  fire_reward: -785.78
  survival_pct: 76.89
  global_health: 44.64
- step: 1494016
  fire_reward: -1005.32
  survival_pct: 75.69
  global_health: 44.47
- step: 1495040
  fire_reward: -801.58
  survival_pct: 77.31
  global_health: 44.69
- step: 1496064
  fire_reward: -605.45
  survival_pct: 78.2
  global_health: 44.7
- step: 1497088
  fire_reward: -514.38
  survival_pct: 78.46
  global_health: 44.76
- step: 1498112
  fire_reward: -1022.75
  survival_pct: 75.16
  global_health: 43.05
- step: 1499136
  fire_reward: -462.45
  survival_pct: 79.17
  global_health: 44.57
- step: 1500160
  fire_reward: -657.77
  survival_pct: 78.48
  global_health: 45.5
- step: 1501184
  fire_reward: -895.55
  survival_pct: 76.21
  global_health: 44.09
- step: 1502208
  fire_reward: -247.84
  survival_pct: 79.93
  global_health: 44.76
- step: 1503232
  fire_reward: -863.39
  survival_pct: 76.25
  global_health: 43.16
- step: 1504256
  fire_reward: -783.83
  survival_pct: 77.44
  global_health: 45.76
- step: 1505280
  fire_reward: -599.34
  survival_pct: 78.17
  global_health: 46.07
- step: 1506304
  fire_reward: -1362.93
  survival_pct: 74.17
  global_health: 43.92
- step: 1507328
  fire_reward: -756.89
  survival_pct: 77.14
  global_health: 44.18
- step: 1508352
  fire_reward: -1223.04
  survival_pct: 74.39
  global_health: 42.64
- step: 1509376
  fire_reward: -600.48
  survival_pct: 78.26
  global_health: 45.84
- step: 1510400
  fire_reward: -806.05
  survival_pct: 76.91
  global_health: 44.8
- step: 1511424
  fire_reward: -791.22
  survival_pct: 77.27
  global_health: 44.03
- step: 1512448
  fire_reward: -1092.79
  survival_pct: 75.35
  global_health: 44.38
- step: 1513472
  fire_reward: -935.83
  survival_pct: 76.59
  global_health: 44.12
- step: 1514496
  fire_reward: -920.9
  survival_pct: 76.52
  global_health: 44.05
- step: 1515520
  fire_reward: -1010.17
  survival_pct: 75.68
  global_health: 43.92
- step: 1516544
  fire_reward: -478.43
  survival_pct: 78.41
  global_health: 44.41
- step: 1517568
  fire_reward: -1366.02
  survival_pct: 74.03
  global_health: 44.14
- step: 1518592
  fire_reward: -1371.43
  survival_pct: 73.42
  global_health: 42.85
- step: 1519616
  fire_reward: -754.31
  survival_pct: 77.78
  global_health: 44.38
- step: 1520640
  fire_reward: -1043.54
  survival_pct: 75.71
  global_health: 45.25
- step: 1521664
  fire_reward: -1072.84
  survival_pct: 75.58
  global_health: 43.53
- step: 1522688
  fire_reward: -782.78
  survival_pct: 77.15
  global_health: 45.24
- step: 1523712
  fire_reward: -1286.88
  survival_pct: 74.0
  global_health: 42.35
- step: 1524736
  fire_reward: -1048.57
  survival_pct: 75.96
  global_health: 44.35
- step: 1525760
  fire_reward: -561.4
  survival_pct: 78.49
  global_health: 44.84
- step: 1526784
  fire_reward: -1069.94
  survival_pct: 75.37
  global_health: 43.5
- step: 1527808
  fire_reward: -642.79
  survival_pct: 77.73
  global_health: 44.77
- step: 1528832
  fire_reward: -695.27
  survival_pct: 78.06
  global_health: 45.07
- step: 1529856
  fire_reward: -606.82
  survival_pct: 78.07
  global_health: 45.06
- step: 1530880
  fire_reward: -567.16
  survival_pct: 78.48
  global_health: 45.15
- step: 1531904
  fire_reward: -828.38
  survival_pct: 76.25
  global_health: 43.76
- step: 1532928
  fire_reward: -829.27
  survival_pct: 77.12
  global_health: 43.93
- step: 1533952
  fire_reward: -933.93
  survival_pct: 76.0
  global_health: 43.73
- step: 1534976
  fire_reward: -972.18
  survival_pct: 76.08
  global_health: 44.79
- step: 1536000
  fire_reward: -1091.65
  survival_pct: 75.76
  global_health: 44.36
- step: 1537024
  fire_reward: -908.13
  survival_pct: 76.45
  global_health: 44.54
- step: 1538048
  fire_reward: -891.52
  survival_pct: 76.14
  global_health: 42.44
- step: 1539072
  fire_reward: -952.4
  survival_pct: 76.32
  global_health: 44.91
- step: 1540096
  fire_reward: -583.86
  survival_pct: 78.17
  global_health: 44.6
- step: 1541120
  fire_reward: -659.76
  survival_pct: 77.7
  global_health: 44.73
- step: 1542144
  fire_reward: -1222.56
  survival_pct: 74.62
  global_health: 43.72
- step: 1543168
  fire_reward: -421.35
  survival_pct: 79.81
  global_health: 45.06
- step: 1544192
  fire_reward: -737.55
  survival_pct: 77.92
  global_health: 45.91
- step: 1545216
  fire_reward: -1260.08
  survival_pct: 74.38
  global_health: 43.39
- step: 1546240
  fire_reward: -311.65
  survival_pct: 80.19
  global_health: 46.64
- step: 1547264
  fire_reward: -870.9
  survival_pct: 76.38
  global_health: 44.85
- step: 1548288
  fire_reward: -909.73
  survival_pct: 76.39
  global_health: 44.35
- step: 1549312
  fire_reward: -887.27
  survival_pct: 76.79
  global_health: 45.11
- step: 1550336
  fire_reward: -833.86
  survival_pct: 76.99
  global_health: 45.17
- step: 1551360
  fire_reward: -929.19
  survival_pct: 76.4
  global_health: 43.69
- step: 1552384
  fire_reward: -807.83
  survival_pct: 77.38
  global_health: 44.41
- step: 1553408
  fire_reward: -1124.59
  survival_pct: 75.26
  global_health: 43.75
- step: 1554432
  fire_reward: -830.34
  survival_pct: 76.83
  global_health: 45.05
- step: 1555456
  fire_reward: -767.36
  survival_pct: 78.33
  global_health: 46.06
- step: 1556480
  fire_reward: -408.36
  survival_pct: 79.73
  global_health: 44.36
- step: 1557504
  fire_reward: -774.39
  survival_pct: 77.41
  global_health: 45.1
- step: 1558528
  fire_reward: -1474.54
  survival_pct: 73.27
  global_health: 43.39
- step: 1559552
  fire_reward: -998.14
  survival_pct: 76.27
  global_health: 45.3
- step: 1560576
  fire_reward: -962.69
  survival_pct: 76.59
  global_health: 45.05
- step: 1561600
  fire_reward: -1191.04
  survival_pct: 74.79
  global_health: 44.29
- step: 1562624
  fire_reward: -854.61
  survival_pct: 77.46
  global_health: 45.2
- step: 1563648
  fire_reward: -1249.6
  survival_pct: 74.44
  global_health: 43.83
- step: 1564672
  fire_reward: -1255.46
  survival_pct: 74.35
  global_health: 43.3
- step: 1565696
  fire_reward: -757.23
  survival_pct: 76.81
  global_health: 43.81
- step: 1566720
  fire_reward: -936.98
  survival_pct: 76.36
  global_health: 43.66
- step: 1567744
  fire_reward: -752.42
  survival_pct: 77.02
  global_health: 44.8
- step: 1568768
  fire_reward: -874.17
  survival_pct: 76.58
  global_health: 44.18
- step: 1569792
  fire_reward: -1054.43
  survival_pct: 74.93
  global_health: 43.44
- step: 1570816
  fire_reward: -1064.7
  survival_pct: 75.76
  global_health: 45.35
- step: 1571840
  fire_reward: -516.79
  survival_pct: 79.24
  global_health: 46.62
- step: 1572864
  fire_reward: -1077.38
  survival_pct: 75.18
  global_health: 44.34
- step: 1573888
  fire_reward: -1232.35
  survival_pct: 74.05
  global_health: 43.46
- step: 1574912
  fire_reward: -1324.12
  survival_pct: 73.64
  global_health: 43.23
- step: 1575936
  fire_reward: -993.92
  survival_pct: 75.96
  global_health: 44.26
- step: 1576960
  fire_reward: -401.31
  survival_pct: 79.56
  global_health: 45.35
- step: 1577984
  fire_reward: -561.34
  survival_pct: 78.77
  global_health: 47.0
- step: 1579008
  fire_reward: -1120.35
  survival_pct: 75.21
  global_health: 43.79
- step: 1580032
  fire_reward: -1387.48
  survival_pct: 73.49
  global_health: 43.58
- step: 1581056
  fire_reward: -839.43
  survival_pct: 76.47
  global_health: 44.12
- step: 1582080
  fire_reward: -355.32
  survival_pct: 79.31
  global_health: 44.41
- step: 1583104
  fire_reward: -770.49
  survival_pct: 77.35
  global_health: 44.14
- step: 1584128
  fire_reward: -1136.25
  survival_pct: 74.64
  global_health: 43.39
- step: 1585152
  fire_reward: -940.22
  survival_pct: 76.25
  global_health: 43.54
- step: 1586176
  fire_reward: -1076.75
  survival_pct: 75.15
  global_health: 43.89
- step: 1587200
  fire_reward: -1018.01
  survival_pct: 75.88
  global_health: 44.48
- step: 1588224
  fire_reward: -491.15
  survival_pct: 78.77
  global_health: 44.73
- step: 1589248
  fire_reward: -791.03
  survival_pct: 77.67
  global_health: 45.14
- step: 1590272
  fire_reward: -722.65
  survival_pct: 77.32
  global_health: 45.42
- step: 1591296
  fire_reward: -685.64
  survival_pct: 78.1
  global_health: 45.43
- step: 1592320
  fire_reward: -767.29
  survival_pct: 77.65
  global_health: 44.8
- step: 1593344
  fire_reward: -861.72
  survival_pct: 76.79
  global_health: 44.68
- step: 1594368
  fire_reward: -792.04
  survival_pct: 77.08
  global_health: 45.23
- step: 1595392
  fire_reward: -750.57
  survival_pct: 77.88
  global_health: 45.64
- step: 1596416
  fire_reward: -933.96
  survival_pct: 76.43
  global_health: 44.28
- step: 1597440
  fire_reward: -1228.72
  survival_pct: 74.69
  global_health: 43.87
- step: 1598464
  fire_reward: -1145.68
  survival_pct: 75.27
  global_health: 44.25
- step: 1599488
  fire_reward: -491.28
  survival_pct: 79.4
  global_health: 45.57
- step: 1600000
  fire_reward: -637.34
  survival_pct: 77.31
  global_health: 44.16
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 1280000
  window_end_step: 1600000
  summaries: 314
  change: -42.418
  change_ci95:
  - -139.881
  - 55.045
  rise: 1828.7
commit: a31544de6a857f0dd3fb2eb9caa1ff4e9c517767
evaluated_at_commit: 62e35bb20a747ec3d5ff68ffa6cb10851ec66d41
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
    survival_pct: 90.0
    survival_pct_sem: 1.373
    global_health: 51.323
    global_health_sem: 0.962
    fire_deaths: 1.9
    smoke_deaths: 4.1
    difficulty: 1850.352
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
    survival_pct: 92.5
    survival_pct_sem: 1.271
    global_health: 55.207
    global_health_sem: 1.12
    fire_deaths: 0.95
    smoke_deaths: 3.55
    difficulty: 2025.162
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
    survival_pct: 93.333
    survival_pct_sem: 1.012
    global_health: 56.225
    global_health_sem: 1.005
    fire_deaths: 0.7
    smoke_deaths: 3.3
    difficulty: 2001.817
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
    survival_pct: 75.5
    survival_pct_sem: 2.294
    global_health: 45.478
    global_health_sem: 1.181
    fire_deaths: 4.95
    smoke_deaths: 9.75
    difficulty: 1832.452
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
shipped_at: '2026-12-24T18:06:36+00:00'
