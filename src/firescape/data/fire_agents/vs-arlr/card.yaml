format: firescape-fire-agent-card v1
name: vs-arlr
note: 'PPO on eq. 10 against the from-scratch arlr robots (ARLR-O, stage 1) on the
  world after 0.2.0: 700,000 robot env steps. --until-flat stopped run fa-arlr-s0
  (main a31544d) at 191,488, its first flat summary after 40 not flat (-7, 95 % -241
  to +228, bound 259). Trained on in a copy (run fa-arlr-s0-long, --resume --no-until-flat
  at main f4c7f4d, no training code changed; same cap, so the learning-rate schedule
  did not move) to the cap of 700,000: the verdict flickered until 495,616 and was
  flat at 200 of the 201 summaries from there to 700,000 (change over the last fifth
  -105 to +133). The 191,488-step agent plays as fire-agent:runs/fire/fa-arlr-s0.'
trained_against: arlr
fire_agent:
  file: fire_agent.pt
  sha256: b4311dd5ae20cfcf1b9315d4c3c5a68e78d05fab12111fc266a73c124927a3f8
  step: 700000
  decisions: 120584
  source: fa-arlr-s0-long/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-arlr-s0-long
  seed: 0
  env_steps: 700000
  decisions: 120584
  updates: 233
  wall_time_s: 2808.8
  config:
    against: arlr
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
    stop: max_steps
    checkpoint_interval: 4096
    keep_checkpoints: 3
    summary_freq: 1024
    seed: 0
    torch_threads: 1
reward_curve:
- step: 1024
  fire_reward: -2238.58
  survival_pct: 68.44
  global_health: 41.24
- step: 2048
  fire_reward: -1648.88
  survival_pct: 72.17
  global_health: 43.04
- step: 3072
  fire_reward: -2024.8
  survival_pct: 69.55
  global_health: 41.4
- step: 4096
  fire_reward: -2283.62
  survival_pct: 69.51
  global_health: 43.46
- step: 5120
  fire_reward: -3058.38
  survival_pct: 63.78
  global_health: 40.02
- step: 6144
  fire_reward: -1245.86
  survival_pct: 75.16
  global_health: 44.4
- step: 7168
  fire_reward: -2005.73
  survival_pct: 69.39
  global_health: 40.75
- step: 8192
  fire_reward: -2181.91
  survival_pct: 68.99
  global_health: 41.79
- step: 9216
  fire_reward: -2159.94
  survival_pct: 68.21
  global_health: 41.06
- step: 10240
  fire_reward: -2513.32
  survival_pct: 66.0
  global_health: 39.67
- step: 11264
  fire_reward: -1748.95
  survival_pct: 71.11
  global_health: 43.21
- step: 12288
  fire_reward: -834.26
  survival_pct: 77.33
  global_health: 45.93
- step: 13312
  fire_reward: -2215.57
  survival_pct: 69.17
  global_health: 42.03
- step: 14336
  fire_reward: -1306.98
  survival_pct: 74.44
  global_health: 44.47
- step: 15360
  fire_reward: -2409.19
  survival_pct: 67.02
  global_health: 40.41
- step: 16384
  fire_reward: -417.12
  survival_pct: 79.71
  global_health: 46.6
- step: 17408
  fire_reward: -967.9
  survival_pct: 75.88
  global_health: 43.54
- step: 18432
  fire_reward: -1549.93
  survival_pct: 72.59
  global_health: 42.59
- step: 19456
  fire_reward: -2782.05
  survival_pct: 64.35
  global_health: 40.03
- step: 20480
  fire_reward: -843.33
  survival_pct: 77.17
  global_health: 45.06
- step: 21504
  fire_reward: -1438.14
  survival_pct: 73.33
  global_health: 42.94
- step: 22528
  fire_reward: -1700.79
  survival_pct: 71.27
  global_health: 42.67
- step: 23552
  fire_reward: -796.27
  survival_pct: 76.18
  global_health: 43.47
- step: 24576
  fire_reward: -1260.01
  survival_pct: 73.77
  global_health: 42.98
- step: 25600
  fire_reward: -380.88
  survival_pct: 79.17
  global_health: 44.86
- step: 26624
  fire_reward: -1655.0
  survival_pct: 71.25
  global_health: 41.35
- step: 27648
  fire_reward: -528.64
  survival_pct: 78.61
  global_health: 45.2
- step: 28672
  fire_reward: -383.95
  survival_pct: 79.04
  global_health: 44.83
- step: 29696
  fire_reward: -1775.82
  survival_pct: 70.33
  global_health: 40.77
- step: 30720
  fire_reward: 97.31
  survival_pct: 83.33
  global_health: 48.02
- step: 31744
  fire_reward: -101.01
  survival_pct: 81.67
  global_health: 46.47
- step: 32768
  fire_reward: 350.4
  survival_pct: 84.42
  global_health: 46.88
- step: 33792
  fire_reward: -716.77
  survival_pct: 77.78
  global_health: 45.51
- step: 34816
  fire_reward: -186.81
  survival_pct: 81.47
  global_health: 46.38
- step: 35840
  fire_reward: -310.59
  survival_pct: 80.78
  global_health: 46.26
- step: 36864
  fire_reward: 78.34
  survival_pct: 82.38
  global_health: 47.68
- step: 37888
  fire_reward: 262.36
  survival_pct: 84.27
  global_health: 47.08
- step: 38912
  fire_reward: 162.63
  survival_pct: 83.77
  global_health: 47.83
- step: 39936
  fire_reward: -566.79
  survival_pct: 78.82
  global_health: 45.23
- step: 40960
  fire_reward: 606.33
  survival_pct: 85.92
  global_health: 47.86
- step: 41984
  fire_reward: 179.02
  survival_pct: 83.86
  global_health: 47.54
- step: 43008
  fire_reward: 387.87
  survival_pct: 84.25
  global_health: 46.76
- step: 44032
  fire_reward: 315.12
  survival_pct: 84.8
  global_health: 48.41
- step: 45056
  fire_reward: 1058.63
  survival_pct: 88.67
  global_health: 49.36
- step: 46080
  fire_reward: 50.71
  survival_pct: 82.31
  global_health: 47.74
- step: 47104
  fire_reward: -395.62
  survival_pct: 79.75
  global_health: 45.67
- step: 48128
  fire_reward: 728.29
  survival_pct: 87.19
  global_health: 49.87
- step: 49152
  fire_reward: 721.15
  survival_pct: 86.78
  global_health: 49.58
- step: 50176
  fire_reward: 757.67
  survival_pct: 87.64
  global_health: 49.31
- step: 51200
  fire_reward: 551.91
  survival_pct: 85.48
  global_health: 48.34
- step: 52224
  fire_reward: 392.7
  survival_pct: 84.61
  global_health: 46.75
- step: 53248
  fire_reward: 765.96
  survival_pct: 86.98
  global_health: 48.97
- step: 54272
  fire_reward: 779.89
  survival_pct: 86.82
  global_health: 48.76
- step: 55296
  fire_reward: 348.51
  survival_pct: 84.54
  global_health: 47.16
- step: 56320
  fire_reward: 656.08
  survival_pct: 85.59
  global_health: 47.59
- step: 57344
  fire_reward: 153.02
  survival_pct: 82.78
  global_health: 47.02
- step: 58368
  fire_reward: 229.65
  survival_pct: 83.7
  global_health: 47.98
- step: 59392
  fire_reward: 226.89
  survival_pct: 84.02
  global_health: 46.79
- step: 60416
  fire_reward: 71.84
  survival_pct: 82.96
  global_health: 46.29
- step: 61440
  fire_reward: -85.22
  survival_pct: 82.0
  global_health: 47.13
- step: 62464
  fire_reward: 473.03
  survival_pct: 85.11
  global_health: 46.56
- step: 63488
  fire_reward: 596.81
  survival_pct: 85.37
  global_health: 47.61
- step: 64512
  fire_reward: 705.51
  survival_pct: 86.42
  global_health: 48.61
- step: 65536
  fire_reward: 106.1
  survival_pct: 83.54
  global_health: 47.86
- step: 66560
  fire_reward: -47.19
  survival_pct: 81.96
  global_health: 46.16
- step: 67584
  fire_reward: 74.16
  survival_pct: 82.71
  global_health: 46.87
- step: 68608
  fire_reward: -48.02
  survival_pct: 81.76
  global_health: 46.56
- step: 69632
  fire_reward: 714.05
  survival_pct: 87.04
  global_health: 48.77
- step: 70656
  fire_reward: 547.87
  survival_pct: 85.45
  global_health: 48.6
- step: 71680
  fire_reward: 356.07
  survival_pct: 84.63
  global_health: 47.76
- step: 72704
  fire_reward: 274.35
  survival_pct: 83.92
  global_health: 46.78
- step: 73728
  fire_reward: 331.36
  survival_pct: 84.74
  global_health: 48.27
- step: 74752
  fire_reward: -56.89
  survival_pct: 81.59
  global_health: 45.47
- step: 75776
  fire_reward: 270.9
  survival_pct: 83.89
  global_health: 47.32
- step: 76800
  fire_reward: 910.86
  survival_pct: 87.41
  global_health: 47.92
- step: 77824
  fire_reward: 641.65
  survival_pct: 85.72
  global_health: 47.24
- step: 78848
  fire_reward: 754.81
  survival_pct: 86.17
  global_health: 47.15
- step: 79872
  fire_reward: 502.36
  survival_pct: 85.07
  global_health: 47.77
- step: 80896
  fire_reward: 731.28
  survival_pct: 86.25
  global_health: 47.52
- step: 81920
  fire_reward: 150.91
  survival_pct: 83.52
  global_health: 47.96
- step: 82944
  fire_reward: 190.28
  survival_pct: 83.42
  global_health: 46.73
- step: 83968
  fire_reward: 159.12
  survival_pct: 83.48
  global_health: 46.98
- step: 84992
  fire_reward: 1020.94
  survival_pct: 88.77
  global_health: 49.2
- step: 86016
  fire_reward: 529.01
  survival_pct: 85.79
  global_health: 47.7
- step: 87040
  fire_reward: 770.07
  survival_pct: 86.21
  global_health: 46.46
- step: 88064
  fire_reward: 154.54
  survival_pct: 82.94
  global_health: 46.29
- step: 89088
  fire_reward: 345.73
  survival_pct: 84.54
  global_health: 48.69
- step: 90112
  fire_reward: 386.63
  survival_pct: 85.0
  global_health: 48.47
- step: 91136
  fire_reward: 17.23
  survival_pct: 82.18
  global_health: 45.37
- step: 92160
  fire_reward: 888.74
  survival_pct: 87.06
  global_health: 47.07
- step: 93184
  fire_reward: 71.78
  survival_pct: 82.32
  global_health: 46.09
- step: 94208
  fire_reward: 451.78
  survival_pct: 84.71
  global_health: 45.26
- step: 95232
  fire_reward: 481.12
  survival_pct: 85.23
  global_health: 47.25
- step: 96256
  fire_reward: 438.96
  survival_pct: 84.67
  global_health: 47.93
- step: 97280
  fire_reward: 654.84
  survival_pct: 85.78
  global_health: 47.81
- step: 98304
  fire_reward: 705.42
  survival_pct: 86.25
  global_health: 48.08
- step: 99328
  fire_reward: 393.99
  survival_pct: 85.0
  global_health: 48.52
- step: 100352
  fire_reward: 145.46
  survival_pct: 82.78
  global_health: 47.23
- step: 101376
  fire_reward: 246.93
  survival_pct: 83.86
  global_health: 47.8
- step: 102400
  fire_reward: 557.66
  survival_pct: 86.27
  global_health: 47.39
- step: 103424
  fire_reward: 292.89
  survival_pct: 84.37
  global_health: 47.73
- step: 104448
  fire_reward: 242.27
  survival_pct: 82.98
  global_health: 45.84
- step: 105472
  fire_reward: 142.56
  survival_pct: 82.68
  global_health: 46.91
- step: 106496
  fire_reward: 165.51
  survival_pct: 82.86
  global_health: 46.67
- step: 107520
  fire_reward: -134.69
  survival_pct: 81.02
  global_health: 46.4
- step: 108544
  fire_reward: 178.17
  survival_pct: 83.19
  global_health: 46.91
- step: 109568
  fire_reward: 231.87
  survival_pct: 83.86
  global_health: 48.0
- step: 110592
  fire_reward: 22.85
  survival_pct: 82.74
  global_health: 47.06
- step: 111616
  fire_reward: 476.66
  survival_pct: 85.09
  global_health: 47.48
- step: 112640
  fire_reward: 481.02
  survival_pct: 83.96
  global_health: 46.92
- step: 113664
  fire_reward: 551.61
  survival_pct: 85.59
  global_health: 48.73
- step: 114688
  fire_reward: 449.61
  survival_pct: 84.83
  global_health: 48.36
- step: 115712
  fire_reward: 787.73
  survival_pct: 86.83
  global_health: 47.56
- step: 116736
  fire_reward: -29.29
  survival_pct: 81.67
  global_health: 45.12
- step: 117760
  fire_reward: 854.56
  survival_pct: 87.13
  global_health: 47.9
- step: 118784
  fire_reward: 481.38
  survival_pct: 84.68
  global_health: 47.96
- step: 119808
  fire_reward: 454.29
  survival_pct: 85.21
  global_health: 48.08
- step: 120832
  fire_reward: 823.28
  survival_pct: 87.22
  global_health: 48.24
- step: 121856
  fire_reward: 551.66
  survival_pct: 85.65
  global_health: 47.81
- step: 122880
  fire_reward: 225.96
  survival_pct: 83.33
  global_health: 46.93
- step: 123904
  fire_reward: 448.77
  survival_pct: 84.68
  global_health: 46.74
- step: 124928
  fire_reward: 325.35
  survival_pct: 83.75
  global_health: 47.29
- step: 125952
  fire_reward: 285.87
  survival_pct: 84.62
  global_health: 47.68
- step: 126976
  fire_reward: 419.22
  survival_pct: 84.8
  global_health: 45.41
- step: 128000
  fire_reward: 650.14
  survival_pct: 85.65
  global_health: 48.06
- step: 129024
  fire_reward: 621.36
  survival_pct: 86.32
  global_health: 48.72
- step: 130048
  fire_reward: 626.62
  survival_pct: 86.49
  global_health: 48.75
- step: 131072
  fire_reward: 26.82
  survival_pct: 82.06
  global_health: 46.81
- step: 132096
  fire_reward: 644.15
  survival_pct: 86.04
  global_health: 47.78
- step: 133120
  fire_reward: 707.64
  survival_pct: 86.08
  global_health: 48.66
- step: 134144
  fire_reward: 17.16
  survival_pct: 82.5
  global_health: 46.35
- step: 135168
  fire_reward: -19.71
  survival_pct: 82.11
  global_health: 46.79
- step: 136192
  fire_reward: 856.57
  survival_pct: 86.88
  global_health: 47.47
- step: 137216
  fire_reward: 660.68
  survival_pct: 86.82
  global_health: 48.36
- step: 138240
  fire_reward: 110.19
  survival_pct: 82.65
  global_health: 45.56
- step: 139264
  fire_reward: -490.84
  survival_pct: 78.82
  global_health: 45.66
- step: 140288
  fire_reward: 363.74
  survival_pct: 84.6
  global_health: 47.61
- step: 141312
  fire_reward: 689.17
  survival_pct: 86.48
  global_health: 48.06
- step: 142336
  fire_reward: 276.38
  survival_pct: 83.94
  global_health: 46.1
- step: 143360
  fire_reward: 371.73
  survival_pct: 84.92
  global_health: 47.2
- step: 144384
  fire_reward: 220.65
  survival_pct: 84.07
  global_health: 47.85
- step: 145408
  fire_reward: 19.92
  survival_pct: 82.46
  global_health: 46.59
- step: 146432
  fire_reward: 514.96
  survival_pct: 85.56
  global_health: 47.72
- step: 147456
  fire_reward: 758.02
  survival_pct: 86.9
  global_health: 49.47
- step: 148480
  fire_reward: 431.69
  survival_pct: 84.26
  global_health: 46.06
- step: 149504
  fire_reward: -13.17
  survival_pct: 82.5
  global_health: 47.21
- step: 150528
  fire_reward: 275.8
  survival_pct: 84.65
  global_health: 47.48
- step: 151552
  fire_reward: 623.27
  survival_pct: 85.75
  global_health: 47.76
- step: 152576
  fire_reward: 371.86
  survival_pct: 84.47
  global_health: 47.46
- step: 153600
  fire_reward: 215.49
  survival_pct: 83.56
  global_health: 46.91
- step: 154624
  fire_reward: -127.65
  survival_pct: 81.83
  global_health: 47.32
- step: 155648
  fire_reward: 502.38
  survival_pct: 85.76
  global_health: 48.22
- step: 156672
  fire_reward: 635.01
  survival_pct: 86.3
  global_health: 48.43
- step: 157696
  fire_reward: 363.05
  survival_pct: 84.24
  global_health: 47.31
- step: 158720
  fire_reward: 644.55
  survival_pct: 86.09
  global_health: 47.46
- step: 159744
  fire_reward: 301.05
  survival_pct: 83.97
  global_health: 47.49
- step: 160768
  fire_reward: 402.77
  survival_pct: 84.42
  global_health: 47.2
- step: 161792
  fire_reward: 515.14
  survival_pct: 85.42
  global_health: 47.75
- step: 162816
  fire_reward: 250.49
  survival_pct: 83.24
  global_health: 45.88
- step: 163840
  fire_reward: 256.11
  survival_pct: 83.58
  global_health: 46.78
- step: 164864
  fire_reward: 324.96
  survival_pct: 84.37
  global_health: 47.24
- step: 165888
  fire_reward: 508.35
  survival_pct: 84.79
  global_health: 46.55
- step: 166912
  fire_reward: 340.47
  survival_pct: 83.89
  global_health: 46.48
- step: 167936
  fire_reward: 447.72
  survival_pct: 85.28
  global_health: 47.87
- step: 168960
  fire_reward: 211.38
  survival_pct: 83.82
  global_health: 47.09
- step: 169984
  fire_reward: 503.25
  survival_pct: 84.44
  global_health: 47.58
- step: 171008
  fire_reward: 323.83
  survival_pct: 84.27
  global_health: 46.96
- step: 172032
  fire_reward: -67.19
  survival_pct: 82.5
  global_health: 46.81
- step: 173056
  fire_reward: 122.43
  survival_pct: 82.92
  global_health: 47.0
- step: 174080
  fire_reward: 402.19
  survival_pct: 84.26
  global_health: 46.28
- step: 175104
  fire_reward: 655.31
  survival_pct: 86.27
  global_health: 48.88
- step: 176128
  fire_reward: -170.63
  survival_pct: 81.48
  global_health: 46.86
- step: 177152
  fire_reward: 294.93
  survival_pct: 83.41
  global_health: 45.72
- step: 178176
  fire_reward: 786.74
  survival_pct: 86.92
  global_health: 48.46
- step: 179200
  fire_reward: 457.93
  survival_pct: 85.36
  global_health: 47.32
- step: 180224
  fire_reward: 492.02
  survival_pct: 85.0
  global_health: 46.08
- step: 181248
  fire_reward: 383.63
  survival_pct: 84.44
  global_health: 47.38
- step: 182272
  fire_reward: 395.56
  survival_pct: 84.42
  global_health: 47.71
- step: 183296
  fire_reward: 321.12
  survival_pct: 84.39
  global_health: 46.45
- step: 184320
  fire_reward: 561.87
  survival_pct: 85.35
  global_health: 47.84
- step: 185344
  fire_reward: 210.79
  survival_pct: 83.1
  global_health: 46.94
- step: 186368
  fire_reward: 400.7
  survival_pct: 84.28
  global_health: 47.35
- step: 187392
  fire_reward: 93.06
  survival_pct: 82.78
  global_health: 45.86
- step: 188416
  fire_reward: 435.43
  survival_pct: 84.71
  global_health: 47.53
- step: 189440
  fire_reward: 152.28
  survival_pct: 82.84
  global_health: 45.78
- step: 190464
  fire_reward: 257.51
  survival_pct: 84.29
  global_health: 47.78
- step: 191488
  fire_reward: 510.46
  survival_pct: 85.29
  global_health: 48.28
- step: 192512
  fire_reward: 36.19
  survival_pct: 82.65
  global_health: 45.8
- step: 193536
  fire_reward: 356.83
  survival_pct: 84.58
  global_health: 47.98
- step: 194560
  fire_reward: 180.29
  survival_pct: 83.33
  global_health: 47.74
- step: 195584
  fire_reward: 155.21
  survival_pct: 82.5
  global_health: 44.74
- step: 196608
  fire_reward: 539.94
  survival_pct: 85.68
  global_health: 48.87
- step: 197632
  fire_reward: 83.86
  survival_pct: 82.22
  global_health: 46.36
- step: 198656
  fire_reward: 166.37
  survival_pct: 83.25
  global_health: 47.15
- step: 199680
  fire_reward: 181.36
  survival_pct: 83.33
  global_health: 46.06
- step: 200704
  fire_reward: 296.75
  survival_pct: 84.13
  global_health: 47.1
- step: 201728
  fire_reward: 265.55
  survival_pct: 83.71
  global_health: 46.12
- step: 202752
  fire_reward: 868.14
  survival_pct: 87.5
  global_health: 48.94
- step: 203776
  fire_reward: 590.07
  survival_pct: 86.23
  global_health: 47.66
- step: 204800
  fire_reward: 93.69
  survival_pct: 82.98
  global_health: 47.67
- step: 205824
  fire_reward: 347.55
  survival_pct: 84.39
  global_health: 47.71
- step: 206848
  fire_reward: -93.07
  survival_pct: 81.9
  global_health: 47.57
- step: 207872
  fire_reward: 384.02
  survival_pct: 84.74
  global_health: 48.53
- step: 208896
  fire_reward: 275.2
  survival_pct: 83.75
  global_health: 46.16
- step: 209920
  fire_reward: -127.31
  survival_pct: 81.57
  global_health: 45.39
- step: 210944
  fire_reward: 279.03
  survival_pct: 83.96
  global_health: 46.55
- step: 211968
  fire_reward: 448.51
  survival_pct: 84.72
  global_health: 47.62
- step: 212992
  fire_reward: 506.11
  survival_pct: 85.26
  global_health: 47.18
- step: 214016
  fire_reward: 526.72
  survival_pct: 85.0
  global_health: 47.1
- step: 215040
  fire_reward: 610.18
  survival_pct: 86.35
  global_health: 48.33
- step: 216064
  fire_reward: 297.71
  survival_pct: 83.53
  global_health: 45.86
- step: 217088
  fire_reward: 396.91
  survival_pct: 84.38
  global_health: 47.28
- step: 218112
  fire_reward: 550.32
  survival_pct: 86.14
  global_health: 49.31
- step: 219136
  fire_reward: 203.27
  survival_pct: 83.83
  global_health: 46.61
- step: 220160
  fire_reward: -99.12
  survival_pct: 81.74
  global_health: 46.69
- step: 221184
  fire_reward: 89.19
  survival_pct: 83.41
  global_health: 47.39
- step: 222208
  fire_reward: 286.4
  survival_pct: 84.49
  global_health: 47.2
- step: 223232
  fire_reward: 31.61
  survival_pct: 82.4
  global_health: 45.95
- step: 224256
  fire_reward: 450.96
  survival_pct: 85.16
  global_health: 47.72
- step: 225280
  fire_reward: 784.36
  survival_pct: 87.73
  global_health: 48.75
- step: 226304
  fire_reward: 493.93
  survival_pct: 85.26
  global_health: 47.48
- step: 227328
  fire_reward: 604.94
  survival_pct: 85.7
  global_health: 47.48
- step: 228352
  fire_reward: 532.77
  survival_pct: 85.08
  global_health: 46.41
- step: 229376
  fire_reward: 532.08
  survival_pct: 86.09
  global_health: 48.78
- step: 230400
  fire_reward: 720.35
  survival_pct: 87.46
  global_health: 49.31
- step: 231424
  fire_reward: 764.38
  survival_pct: 86.75
  global_health: 47.45
- step: 232448
  fire_reward: 262.94
  survival_pct: 83.67
  global_health: 47.29
- step: 233472
  fire_reward: 571.08
  survival_pct: 85.58
  global_health: 48.88
- step: 234496
  fire_reward: 240.66
  survival_pct: 83.4
  global_health: 46.23
- step: 235520
  fire_reward: 199.77
  survival_pct: 83.56
  global_health: 47.51
- step: 236544
  fire_reward: 45.35
  survival_pct: 82.37
  global_health: 46.9
- step: 237568
  fire_reward: 446.48
  survival_pct: 85.08
  global_health: 47.39
- step: 238592
  fire_reward: 768.6
  survival_pct: 85.75
  global_health: 47.1
- step: 239616
  fire_reward: 954.81
  survival_pct: 87.81
  global_health: 47.96
- step: 240640
  fire_reward: 292.82
  survival_pct: 83.33
  global_health: 46.33
- step: 241664
  fire_reward: 302.91
  survival_pct: 83.7
  global_health: 47.05
- step: 242688
  fire_reward: 370.63
  survival_pct: 84.27
  global_health: 47.32
- step: 243712
  fire_reward: 54.11
  survival_pct: 82.47
  global_health: 46.26
- step: 244736
  fire_reward: 175.31
  survival_pct: 83.61
  global_health: 46.95
- step: 245760
  fire_reward: 225.06
  survival_pct: 83.85
  global_health: 48.0
- step: 246784
  fire_reward: -4.11
  survival_pct: 82.46
  global_health: 46.31
- step: 247808
  fire_reward: 652.28
  survival_pct: 86.67
  global_health: 49.02
- step: 248832
  fire_reward: 758.43
  survival_pct: 86.33
  global_health: 47.56
- step: 249856
  fire_reward: -12.68
  survival_pct: 82.81
  global_health: 47.87
- step: 250880
  fire_reward: 123.03
  survival_pct: 83.49
  global_health: 48.32
- step: 251904
  fire_reward: 437.16
  survival_pct: 84.56
  global_health: 45.55
- step: 252928
  fire_reward: 885.49
  survival_pct: 87.7
  global_health: 48.03
- step: 253952
  fire_reward: 827.02
  survival_pct: 87.54
  global_health: 49.3
- step: 254976
  fire_reward: 158.8
  survival_pct: 83.44
  global_health: 48.16
- step: 256000
  fire_reward: 265.64
  survival_pct: 83.92
  global_health: 47.98
- step: 257024
  fire_reward: 349.78
  survival_pct: 84.51
  global_health: 46.92
- step: 258048
  fire_reward: 492.7
  survival_pct: 84.91
  global_health: 47.05
- step: 259072
  fire_reward: 79.45
  survival_pct: 82.25
  global_health: 47.1
- step: 260096
  fire_reward: 298.43
  survival_pct: 84.84
  global_health: 48.26
- step: 261120
  fire_reward: -48.3
  survival_pct: 81.98
  global_health: 47.39
- step: 262144
  fire_reward: 400.01
  survival_pct: 85.3
  global_health: 47.75
- step: 263168
  fire_reward: 244.31
  survival_pct: 82.95
  global_health: 45.41
- step: 264192
  fire_reward: 423.07
  survival_pct: 84.0
  global_health: 47.55
- step: 265216
  fire_reward: -331.63
  survival_pct: 80.12
  global_health: 46.89
- step: 266240
  fire_reward: 389.69
  survival_pct: 84.17
  global_health: 47.15
- step: 267264
  fire_reward: 324.03
  survival_pct: 84.12
  global_health: 47.13
- step: 268288
  fire_reward: 417.82
  survival_pct: 85.07
  global_health: 47.69
- step: 269312
  fire_reward: -38.37
  survival_pct: 81.67
  global_health: 44.59
- step: 270336
  fire_reward: 630.5
  survival_pct: 86.52
  global_health: 47.64
- step: 271360
  fire_reward: 414.88
  survival_pct: 84.5
  global_health: 46.37
- step: 272384
  fire_reward: 337.81
  survival_pct: 85.3
  global_health: 49.08
- step: 273408
  fire_reward: 338.91
  survival_pct: 84.47
  global_health: 46.73
- step: 274432
  fire_reward: 336.21
  survival_pct: 84.28
  global_health: 47.15
- step: 275456
  fire_reward: 418.43
  survival_pct: 85.44
  global_health: 49.69
- step: 276480
  fire_reward: 623.23
  survival_pct: 86.0
  global_health: 49.01
- step: 277504
  fire_reward: 462.13
  survival_pct: 85.53
  global_health: 48.35
- step: 278528
  fire_reward: 383.88
  survival_pct: 84.32
  global_health: 47.81
- step: 279552
  fire_reward: 140.04
  survival_pct: 83.16
  global_health: 47.48
- step: 280576
  fire_reward: 159.25
  survival_pct: 83.71
  global_health: 47.74
- step: 281600
  fire_reward: 475.42
  survival_pct: 84.48
  global_health: 46.61
- step: 282624
  fire_reward: 711.81
  survival_pct: 86.44
  global_health: 48.09
- step: 283648
  fire_reward: -362.6
  survival_pct: 80.0
  global_health: 45.88
- step: 284672
  fire_reward: 729.03
  survival_pct: 86.75
  global_health: 48.64
- step: 285696
  fire_reward: 579.69
  survival_pct: 86.08
  global_health: 48.71
- step: 286720
  fire_reward: 414.11
  survival_pct: 84.71
  global_health: 47.78
- step: 287744
  fire_reward: 729.26
  survival_pct: 86.27
  global_health: 47.32
- step: 288768
  fire_reward: 700.75
  survival_pct: 86.75
  global_health: 48.78
- step: 289792
  fire_reward: 671.4
  survival_pct: 85.46
  global_health: 46.55
- step: 290816
  fire_reward: 46.76
  survival_pct: 82.94
  global_health: 47.73
- step: 291840
  fire_reward: 605.52
  survival_pct: 86.39
  global_health: 48.9
- step: 292864
  fire_reward: 198.13
  survival_pct: 83.07
  global_health: 46.6
- step: 293888
  fire_reward: 34.23
  survival_pct: 82.81
  global_health: 47.09
- step: 294912
  fire_reward: 590.9
  survival_pct: 86.05
  global_health: 48.45
- step: 295936
  fire_reward: -565.03
  survival_pct: 78.61
  global_health: 44.63
- step: 296960
  fire_reward: 685.12
  survival_pct: 86.83
  global_health: 47.97
- step: 297984
  fire_reward: 193.08
  survival_pct: 83.86
  global_health: 47.29
- step: 299008
  fire_reward: 611.04
  survival_pct: 86.16
  global_health: 48.36
- step: 300032
  fire_reward: 239.98
  survival_pct: 83.96
  global_health: 47.4
- step: 301056
  fire_reward: 142.71
  survival_pct: 84.12
  global_health: 48.76
- step: 302080
  fire_reward: 280.86
  survival_pct: 84.09
  global_health: 47.73
- step: 303104
  fire_reward: 534.39
  survival_pct: 85.69
  global_health: 47.79
- step: 304128
  fire_reward: 314.33
  survival_pct: 84.68
  global_health: 47.39
- step: 305152
  fire_reward: 243.21
  survival_pct: 83.89
  global_health: 46.95
- step: 306176
  fire_reward: 85.86
  survival_pct: 83.33
  global_health: 47.08
- step: 307200
  fire_reward: 832.73
  survival_pct: 87.12
  global_health: 48.25
- step: 308224
  fire_reward: 294.37
  survival_pct: 84.09
  global_health: 47.38
- step: 309248
  fire_reward: 670.43
  survival_pct: 85.74
  global_health: 46.8
- step: 310272
  fire_reward: 441.89
  survival_pct: 84.56
  global_health: 46.42
- step: 311296
  fire_reward: -334.23
  survival_pct: 80.25
  global_health: 44.99
- step: 312320
  fire_reward: 728.16
  survival_pct: 86.59
  global_health: 48.82
- step: 313344
  fire_reward: 225.04
  survival_pct: 83.57
  global_health: 46.52
- step: 314368
  fire_reward: 515.46
  survival_pct: 85.7
  global_health: 47.82
- step: 315392
  fire_reward: -122.98
  survival_pct: 81.4
  global_health: 45.46
- step: 316416
  fire_reward: -43.25
  survival_pct: 81.58
  global_health: 45.45
- step: 317440
  fire_reward: 168.74
  survival_pct: 83.19
  global_health: 45.99
- step: 318464
  fire_reward: 658.68
  survival_pct: 86.43
  global_health: 47.47
- step: 319488
  fire_reward: 496.9
  survival_pct: 85.14
  global_health: 47.02
- step: 320512
  fire_reward: 626.17
  survival_pct: 86.27
  global_health: 49.25
- step: 321536
  fire_reward: 127.3
  survival_pct: 83.52
  global_health: 47.58
- step: 322560
  fire_reward: 518.97
  survival_pct: 85.27
  global_health: 47.35
- step: 323584
  fire_reward: 354.51
  survival_pct: 84.21
  global_health: 46.98
- step: 324608
  fire_reward: 558.39
  survival_pct: 85.79
  global_health: 47.66
- step: 325632
  fire_reward: 479.87
  survival_pct: 84.62
  global_health: 46.38
- step: 326656
  fire_reward: 369.43
  survival_pct: 85.08
  global_health: 48.59
- step: 327680
  fire_reward: 729.57
  survival_pct: 86.52
  global_health: 47.93
- step: 328704
  fire_reward: 480.69
  survival_pct: 84.82
  global_health: 46.7
- step: 329728
  fire_reward: 644.69
  survival_pct: 86.53
  global_health: 49.0
- step: 330752
  fire_reward: 320.23
  survival_pct: 84.0
  global_health: 45.97
- step: 331776
  fire_reward: 358.48
  survival_pct: 84.12
  global_health: 46.75
- step: 332800
  fire_reward: 533.76
  survival_pct: 85.56
  global_health: 47.78
- step: 333824
  fire_reward: 318.19
  survival_pct: 84.7
  global_health: 47.66
- step: 334848
  fire_reward: -47.57
  survival_pct: 81.67
  global_health: 45.69
- step: 335872
  fire_reward: 561.37
  survival_pct: 85.92
  global_health: 48.49
- step: 336896
  fire_reward: 596.23
  survival_pct: 85.58
  global_health: 47.14
- step: 337920
  fire_reward: 538.74
  survival_pct: 85.7
  global_health: 48.61
- step: 338944
  fire_reward: 315.36
  survival_pct: 84.47
  global_health: 47.77
- step: 339968
  fire_reward: 71.76
  survival_pct: 83.11
  global_health: 46.87
- step: 340992
  fire_reward: 96.76
  survival_pct: 83.56
  global_health: 48.09
- step: 342016
  fire_reward: 459.55
  survival_pct: 85.26
  global_health: 47.69
- step: 343040
  fire_reward: 283.84
  survival_pct: 83.61
  global_health: 46.14
- step: 344064
  fire_reward: 867.73
  survival_pct: 88.17
  global_health: 49.62
- step: 345088
  fire_reward: 631.12
  survival_pct: 85.98
  global_health: 48.52
- step: 346112
  fire_reward: 509.8
  survival_pct: 85.53
  global_health: 47.18
- step: 347136
  fire_reward: 741.53
  survival_pct: 86.21
  global_health: 47.3
- step: 348160
  fire_reward: 486.98
  survival_pct: 85.29
  global_health: 47.83
- step: 349184
  fire_reward: 413.89
  survival_pct: 84.44
  global_health: 47.74
- step: 350208
  fire_reward: 737.99
  survival_pct: 87.7
  global_health: 49.09
- step: 351232
  fire_reward: 351.62
  survival_pct: 84.9
  global_health: 48.36
- step: 352256
  fire_reward: 554.08
  survival_pct: 84.79
  global_health: 46.63
- step: 353280
  fire_reward: 514.38
  survival_pct: 84.83
  global_health: 47.42
- step: 354304
  fire_reward: 753.3
  survival_pct: 87.38
  global_health: 48.81
- step: 355328
  fire_reward: 730.96
  survival_pct: 86.67
  global_health: 48.59
- step: 356352
  fire_reward: 696.49
  survival_pct: 87.2
  global_health: 49.74
- step: 357376
  fire_reward: 627.17
  survival_pct: 86.58
  global_health: 48.91
- step: 358400
  fire_reward: 646.7
  survival_pct: 86.11
  global_health: 48.07
- step: 359424
  fire_reward: 104.56
  survival_pct: 83.25
  global_health: 47.16
- step: 360448
  fire_reward: 477.42
  survival_pct: 85.38
  global_health: 48.56
- step: 361472
  fire_reward: 387.36
  survival_pct: 84.39
  global_health: 47.85
- step: 362496
  fire_reward: 912.78
  survival_pct: 87.28
  global_health: 48.03
- step: 363520
  fire_reward: -50.59
  survival_pct: 82.25
  global_health: 46.38
- step: 364544
  fire_reward: 342.6
  survival_pct: 84.17
  global_health: 48.55
- step: 365568
  fire_reward: 788.74
  survival_pct: 86.57
  global_health: 48.11
- step: 366592
  fire_reward: 638.46
  survival_pct: 86.27
  global_health: 47.01
- step: 367616
  fire_reward: 441.3
  survival_pct: 85.16
  global_health: 46.96
- step: 368640
  fire_reward: -136.69
  survival_pct: 80.96
  global_health: 46.49
- step: 369664
  fire_reward: 207.39
  survival_pct: 83.58
  global_health: 46.93
- step: 370688
  fire_reward: 221.2
  survival_pct: 83.48
  global_health: 46.76
- step: 371712
  fire_reward: 650.68
  survival_pct: 86.57
  global_health: 47.45
- step: 372736
  fire_reward: 154.85
  survival_pct: 83.67
  global_health: 46.77
- step: 373760
  fire_reward: 166.93
  survival_pct: 83.0
  global_health: 46.73
- step: 374784
  fire_reward: 24.33
  survival_pct: 82.03
  global_health: 45.55
- step: 375808
  fire_reward: 865.47
  survival_pct: 87.4
  global_health: 48.6
- step: 376832
  fire_reward: 830.65
  survival_pct: 86.74
  global_health: 46.99
- step: 377856
  fire_reward: 352.61
  survival_pct: 85.0
  global_health: 48.34
- step: 378880
  fire_reward: 343.08
  survival_pct: 84.61
  global_health: 45.59
- step: 379904
  fire_reward: 148.27
  survival_pct: 83.33
  global_health: 46.61
- step: 380928
  fire_reward: 159.87
  survival_pct: 83.42
  global_health: 47.22
- step: 381952
  fire_reward: -278.87
  survival_pct: 80.79
  global_health: 45.17
- step: 382976
  fire_reward: 651.62
  survival_pct: 86.29
  global_health: 48.12
- step: 384000
  fire_reward: 311.72
  survival_pct: 84.26
  global_health: 48.52
- step: 385024
  fire_reward: 430.13
  survival_pct: 85.0
  global_health: 48.06
- step: 386048
  fire_reward: -74.54
  survival_pct: 81.96
  global_health: 46.98
- step: 387072
  fire_reward: 467.47
  survival_pct: 84.74
  global_health: 47.62
- step: 388096
  fire_reward: 11.57
  survival_pct: 83.18
  global_health: 48.04
- step: 389120
  fire_reward: 790.82
  survival_pct: 87.08
  global_health: 48.74
- step: 390144
  fire_reward: 665.52
  survival_pct: 85.78
  global_health: 46.66
- step: 391168
  fire_reward: 688.92
  survival_pct: 86.73
  global_health: 48.39
- step: 392192
  fire_reward: 443.72
  survival_pct: 84.68
  global_health: 46.92
- step: 393216
  fire_reward: 667.2
  survival_pct: 86.67
  global_health: 47.67
- step: 394240
  fire_reward: -143.39
  survival_pct: 81.89
  global_health: 46.55
- step: 395264
  fire_reward: 581.38
  survival_pct: 85.69
  global_health: 47.29
- step: 396288
  fire_reward: 155.89
  survival_pct: 83.58
  global_health: 46.92
- step: 397312
  fire_reward: 113.25
  survival_pct: 83.4
  global_health: 47.74
- step: 398336
  fire_reward: 495.58
  survival_pct: 85.96
  global_health: 48.81
- step: 399360
  fire_reward: -111.79
  survival_pct: 82.05
  global_health: 46.55
- step: 400384
  fire_reward: 551.28
  survival_pct: 85.3
  global_health: 47.41
- step: 401408
  fire_reward: 398.31
  survival_pct: 85.07
  global_health: 47.51
- step: 402432
  fire_reward: 451.89
  survival_pct: 85.15
  global_health: 46.49
- step: 403456
  fire_reward: -108.95
  survival_pct: 82.03
  global_health: 46.49
- step: 404480
  fire_reward: 84.05
  survival_pct: 83.33
  global_health: 48.09
- step: 405504
  fire_reward: 358.21
  survival_pct: 84.62
  global_health: 47.43
- step: 406528
  fire_reward: 378.44
  survival_pct: 85.08
  global_health: 47.71
- step: 407552
  fire_reward: 411.28
  survival_pct: 85.42
  global_health: 48.21
- step: 408576
  fire_reward: 643.48
  survival_pct: 85.69
  global_health: 46.58
- step: 409600
  fire_reward: 297.62
  survival_pct: 84.2
  global_health: 47.41
- step: 410624
  fire_reward: 448.88
  survival_pct: 85.64
  global_health: 47.55
- step: 411648
  fire_reward: 647.38
  survival_pct: 86.39
  global_health: 47.62
- step: 412672
  fire_reward: 243.46
  survival_pct: 84.47
  global_health: 47.32
- step: 413696
  fire_reward: 294.68
  survival_pct: 84.51
  global_health: 46.49
- step: 414720
  fire_reward: 358.8
  survival_pct: 84.87
  global_health: 47.9
- step: 415744
  fire_reward: 556.75
  survival_pct: 86.03
  global_health: 48.26
- step: 416768
  fire_reward: 510.96
  survival_pct: 85.8
  global_health: 47.66
- step: 417792
  fire_reward: 328.6
  survival_pct: 84.6
  global_health: 48.11
- step: 418816
  fire_reward: 457.99
  survival_pct: 85.38
  global_health: 47.77
- step: 419840
  fire_reward: 743.02
  survival_pct: 87.14
  global_health: 48.47
- step: 420864
  fire_reward: 140.51
  survival_pct: 83.07
  global_health: 47.72
- step: 421888
  fire_reward: 533.36
  survival_pct: 85.97
  global_health: 47.84
- step: 422912
  fire_reward: 296.1
  survival_pct: 84.39
  global_health: 47.11
- step: 423936
  fire_reward: 433.41
  survival_pct: 84.92
  global_health: 47.33
- step: 424960
  fire_reward: 760.13
  survival_pct: 87.13
  global_health: 48.26
- step: 425984
  fire_reward: 645.55
  survival_pct: 85.87
  global_health: 48.06
- step: 427008
  fire_reward: 466.12
  survival_pct: 85.73
  global_health: 47.99
- step: 428032
  fire_reward: 184.21
  survival_pct: 83.25
  global_health: 46.89
- step: 429056
  fire_reward: -99.81
  survival_pct: 82.42
  global_health: 47.4
- step: 430080
  fire_reward: 181.89
  survival_pct: 83.17
  global_health: 46.07
- step: 431104
  fire_reward: 607.26
  survival_pct: 86.53
  global_health: 49.02
- step: 432128
  fire_reward: 225.38
  survival_pct: 83.68
  global_health: 46.86
- step: 433152
  fire_reward: 650.72
  survival_pct: 86.83
  global_health: 48.77
- step: 434176
  fire_reward: 293.37
  survival_pct: 84.2
  global_health: 47.63
- step: 435200
  fire_reward: 123.63
  survival_pct: 82.9
  global_health: 47.46
- step: 436224
  fire_reward: 548.41
  survival_pct: 85.95
  global_health: 48.47
- step: 437248
  fire_reward: 996.18
  survival_pct: 88.44
  global_health: 49.52
- step: 438272
  fire_reward: 404.42
  survival_pct: 84.86
  global_health: 47.17
- step: 439296
  fire_reward: -42.63
  survival_pct: 82.01
  global_health: 45.26
- step: 440320
  fire_reward: 65.5
  survival_pct: 83.22
  global_health: 47.27
- step: 441344
  fire_reward: 175.94
  survival_pct: 84.08
  global_health: 48.74
- step: 442368
  fire_reward: 520.0
  survival_pct: 85.83
  global_health: 48.74
- step: 443392
  fire_reward: 471.85
  survival_pct: 84.91
  global_health: 46.85
- step: 444416
  fire_reward: 264.22
  survival_pct: 83.48
  global_health: 46.06
- step: 445440
  fire_reward: 831.07
  survival_pct: 87.75
  global_health: 49.33
- step: 446464
  fire_reward: 312.51
  survival_pct: 84.35
  global_health: 48.22
- step: 447488
  fire_reward: 147.85
  survival_pct: 83.62
  global_health: 47.91
- step: 448512
  fire_reward: 275.47
  survival_pct: 84.4
  global_health: 47.12
- step: 449536
  fire_reward: 284.82
  survival_pct: 84.09
  global_health: 46.86
- step: 450560
  fire_reward: 378.24
  survival_pct: 84.39
  global_health: 47.79
- step: 451584
  fire_reward: 413.0
  survival_pct: 84.35
  global_health: 46.35
- step: 452608
  fire_reward: 239.6
  survival_pct: 83.7
  global_health: 46.61
- step: 453632
  fire_reward: 32.19
  survival_pct: 82.7
  global_health: 46.32
- step: 454656
  fire_reward: 607.04
  survival_pct: 86.45
  global_health: 49.63
- step: 455680
  fire_reward: 445.95
  survival_pct: 85.2
  global_health: 47.01
- step: 456704
  fire_reward: 684.43
  survival_pct: 87.22
  global_health: 48.97
- step: 457728
  fire_reward: 500.33
  survival_pct: 85.65
  global_health: 48.14
- step: 458752
  fire_reward: 691.35
  survival_pct: 85.69
  global_health: 47.07
- step: 459776
  fire_reward: 415.64
  survival_pct: 85.17
  global_health: 47.59
- step: 460800
  fire_reward: 343.1
  survival_pct: 83.89
  global_health: 46.61
- step: 461824
  fire_reward: 476.41
  survival_pct: 84.68
  global_health: 47.7
- step: 462848
  fire_reward: 420.24
  survival_pct: 84.64
  global_health: 46.94
- step: 463872
  fire_reward: 278.05
  survival_pct: 84.09
  global_health: 46.72
- step: 464896
  fire_reward: 507.65
  survival_pct: 84.92
  global_health: 47.6
- step: 465920
  fire_reward: 722.23
  survival_pct: 87.11
  global_health: 47.51
- step: 466944
  fire_reward: 792.47
  survival_pct: 87.05
  global_health: 48.03
- step: 467968
  fire_reward: 582.9
  survival_pct: 86.53
  global_health: 49.58
- step: 468992
  fire_reward: 731.67
  survival_pct: 86.33
  global_health: 47.48
- step: 470016
  fire_reward: 311.95
  survival_pct: 84.65
  global_health: 47.14
- step: 471040
  fire_reward: 319.0
  survival_pct: 84.64
  global_health: 47.83
- step: 472064
  fire_reward: 103.13
  survival_pct: 82.87
  global_health: 46.26
- step: 473088
  fire_reward: 331.4
  survival_pct: 85.22
  global_health: 48.65
- step: 474112
  fire_reward: 732.06
  survival_pct: 86.9
  global_health: 49.01
- step: 475136
  fire_reward: 522.25
  survival_pct: 85.56
  global_health: 47.93
- step: 476160
  fire_reward: 804.63
  survival_pct: 87.96
  global_health: 49.95
- step: 477184
  fire_reward: 25.34
  survival_pct: 82.46
  global_health: 47.06
- step: 478208
  fire_reward: 790.44
  survival_pct: 87.11
  global_health: 48.45
- step: 479232
  fire_reward: 447.37
  survival_pct: 84.39
  global_health: 46.76
- step: 480256
  fire_reward: 901.77
  survival_pct: 87.46
  global_health: 47.78
- step: 481280
  fire_reward: 68.31
  survival_pct: 82.41
  global_health: 44.83
- step: 482304
  fire_reward: 620.59
  survival_pct: 85.92
  global_health: 47.29
- step: 483328
  fire_reward: 209.17
  survival_pct: 84.09
  global_health: 47.58
- step: 484352
  fire_reward: 141.58
  survival_pct: 83.33
  global_health: 46.87
- step: 485376
  fire_reward: 293.46
  survival_pct: 83.89
  global_health: 46.97
- step: 486400
  fire_reward: 340.74
  survival_pct: 83.97
  global_health: 46.5
- step: 487424
  fire_reward: 469.16
  survival_pct: 85.46
  global_health: 48.95
- step: 488448
  fire_reward: 596.96
  survival_pct: 85.0
  global_health: 47.5
- step: 489472
  fire_reward: 133.24
  survival_pct: 83.17
  global_health: 47.63
- step: 490496
  fire_reward: 315.27
  survival_pct: 84.27
  global_health: 46.95
- step: 491520
  fire_reward: 1022.59
  survival_pct: 88.43
  global_health: 49.23
- step: 492544
  fire_reward: 439.78
  survival_pct: 85.09
  global_health: 47.78
- step: 493568
  fire_reward: 55.97
  survival_pct: 83.33
  global_health: 47.35
- step: 494592
  fire_reward: 72.8
  survival_pct: 83.16
  global_health: 48.26
- step: 495616
  fire_reward: 33.73
  survival_pct: 83.08
  global_health: 46.57
- step: 496640
  fire_reward: 156.41
  survival_pct: 83.6
  global_health: 47.43
- step: 497664
  fire_reward: 114.17
  survival_pct: 83.25
  global_health: 47.33
- step: 498688
  fire_reward: 408.9
  survival_pct: 85.07
  global_health: 47.65
- step: 499712
  fire_reward: 541.48
  survival_pct: 84.92
  global_health: 46.91
- step: 500736
  fire_reward: 17.34
  survival_pct: 82.17
  global_health: 45.72
- step: 501760
  fire_reward: 274.82
  survival_pct: 83.95
  global_health: 46.83
- step: 502784
  fire_reward: 468.55
  survival_pct: 85.65
  global_health: 48.0
- step: 503808
  fire_reward: 564.54
  survival_pct: 85.68
  global_health: 47.24
- step: 504832
  fire_reward: 1006.94
  survival_pct: 88.0
  global_health: 48.82
- step: 505856
  fire_reward: 476.61
  survival_pct: 85.24
  global_health: 47.03
- step: 506880
  fire_reward: 105.79
  survival_pct: 82.43
  global_health: 46.38
- step: 507904
  fire_reward: 170.58
  survival_pct: 83.65
  global_health: 46.44
- step: 508928
  fire_reward: 324.6
  survival_pct: 85.0
  global_health: 47.96
- step: 509952
  fire_reward: 487.93
  survival_pct: 85.0
  global_health: 46.92
- step: 510976
  fire_reward: 582.44
  survival_pct: 86.83
  global_health: 48.36
- step: 512000
  fire_reward: 617.84
  survival_pct: 86.52
  global_health: 48.33
- step: 513024
  fire_reward: 527.32
  survival_pct: 85.33
  global_health: 47.93
- step: 514048
  fire_reward: 536.26
  survival_pct: 85.83
  global_health: 47.42
- step: 515072
  fire_reward: 61.57
  survival_pct: 82.64
  global_health: 45.31
- step: 516096
  fire_reward: 426.18
  survival_pct: 84.31
  global_health: 46.1
- step: 517120
  fire_reward: 738.15
  survival_pct: 86.84
  global_health: 48.73
- step: 518144
  fire_reward: 179.77
  survival_pct: 83.33
  global_health: 46.23
- step: 519168
  fire_reward: 391.81
  survival_pct: 84.52
  global_health: 46.55
- step: 520192
  fire_reward: 121.29
  survival_pct: 83.18
  global_health: 46.93
- step: 521216
  fire_reward: 755.42
  survival_pct: 86.81
  global_health: 48.32
- step: 522240
  fire_reward: 340.89
  survival_pct: 84.75
  global_health: 46.61
- step: 523264
  fire_reward: 216.85
  survival_pct: 84.06
  global_health: 46.52
- step: 524288
  fire_reward: 610.48
  survival_pct: 85.97
  global_health: 47.52
- step: 525312
  fire_reward: 521.28
  survival_pct: 85.49
  global_health: 46.78
- step: 526336
  fire_reward: 680.73
  survival_pct: 86.41
  global_health: 47.84
- step: 527360
  fire_reward: -61.73
  survival_pct: 82.2
  global_health: 45.7
- step: 528384
  fire_reward: 251.77
  survival_pct: 84.2
  global_health: 47.78
- step: 529408
  fire_reward: 620.45
  survival_pct: 85.76
  global_health: 47.63
- step: 530432
  fire_reward: 257.48
  survival_pct: 83.67
  global_health: 47.04
- step: 531456
  fire_reward: 351.59
  survival_pct: 84.62
  global_health: 46.72
- step: 532480
  fire_reward: 363.33
  survival_pct: 83.99
  global_health: 46.36
- step: 533504
  fire_reward: 329.66
  survival_pct: 84.42
  global_health: 46.17
- step: 534528
  fire_reward: 368.66
  survival_pct: 84.76
  global_health: 46.69
- step: 535552
  fire_reward: 576.48
  survival_pct: 86.11
  global_health: 48.34
- step: 536576
  fire_reward: 273.29
  survival_pct: 84.68
  global_health: 47.24
- step: 537600
  fire_reward: 253.15
  survival_pct: 84.29
  global_health: 47.17
- step: 538624
  fire_reward: 247.4
  survival_pct: 83.6
  global_health: 46.81
- step: 539648
  fire_reward: 388.65
  survival_pct: 84.86
  global_health: 48.6
- step: 540672
  fire_reward: 344.69
  survival_pct: 84.36
  global_health: 47.05
- step: 541696
  fire_reward: 132.63
  survival_pct: 83.64
  global_health: 46.99
- step: 542720
  fire_reward: 167.39
  survival_pct: 83.49
  global_health: 46.73
- step: 543744
  fire_reward: 827.96
  survival_pct: 86.25
  global_health: 47.52
- step: 544768
  fire_reward: 653.58
  survival_pct: 86.98
  global_health: 49.04
- step: 545792
  fire_reward: 73.96
  survival_pct: 82.72
  global_health: 46.0
- step: 546816
  fire_reward: 471.04
  survival_pct: 85.33
  global_health: 47.72
- step: 547840
  fire_reward: 530.05
  survival_pct: 85.61
  global_health: 48.33
- step: 548864
  fire_reward: 335.22
  survival_pct: 84.58
  global_health: 47.0
- step: 549888
  fire_reward: 162.07
  survival_pct: 83.19
  global_health: 45.84
- step: 550912
  fire_reward: 576.22
  survival_pct: 85.96
  global_health: 47.47
- step: 551936
  fire_reward: 173.31
  survival_pct: 83.57
  global_health: 48.05
- step: 552960
  fire_reward: 243.33
  survival_pct: 84.67
  global_health: 48.39
- step: 553984
  fire_reward: 613.03
  survival_pct: 85.96
  global_health: 48.33
- step: 555008
  fire_reward: 549.34
  survival_pct: 85.69
  global_health: 48.38
- step: 556032
  fire_reward: 251.55
  survival_pct: 83.46
  global_health: 46.16
- step: 557056
  fire_reward: 314.25
  survival_pct: 84.76
  global_health: 47.13
- step: 558080
  fire_reward: 584.09
  survival_pct: 85.93
  global_health: 47.9
- step: 559104
  fire_reward: 476.17
  survival_pct: 85.56
  global_health: 48.07
- step: 560128
  fire_reward: 176.28
  survival_pct: 83.56
  global_health: 47.36
- step: 561152
  fire_reward: 950.2
  survival_pct: 88.16
  global_health: 49.23
- step: 562176
  fire_reward: 650.57
  survival_pct: 86.25
  global_health: 48.61
- step: 563200
  fire_reward: 208.13
  survival_pct: 83.5
  global_health: 46.64
- step: 564224
  fire_reward: 244.0
  survival_pct: 84.17
  global_health: 46.4
- step: 565248
  fire_reward: 233.79
  survival_pct: 83.83
  global_health: 47.78
- step: 566272
  fire_reward: 676.44
  survival_pct: 86.93
  global_health: 48.66
- step: 567296
  fire_reward: 152.09
  survival_pct: 84.03
  global_health: 47.29
- step: 568320
  fire_reward: 458.52
  survival_pct: 85.1
  global_health: 47.71
- step: 569344
  fire_reward: 206.83
  survival_pct: 84.13
  global_health: 46.53
- step: 570368
  fire_reward: 547.43
  survival_pct: 85.68
  global_health: 48.2
- step: 571392
  fire_reward: 273.53
  survival_pct: 84.26
  global_health: 48.54
- step: 572416
  fire_reward: 304.14
  survival_pct: 84.03
  global_health: 47.14
- step: 573440
  fire_reward: 621.93
  survival_pct: 86.09
  global_health: 48.96
- step: 574464
  fire_reward: 366.45
  survival_pct: 84.08
  global_health: 46.61
- step: 575488
  fire_reward: 523.72
  survival_pct: 85.62
  global_health: 47.12
- step: 576512
  fire_reward: 462.99
  survival_pct: 85.24
  global_health: 48.0
- step: 577536
  fire_reward: 262.33
  survival_pct: 84.05
  global_health: 46.97
- step: 578560
  fire_reward: 213.96
  survival_pct: 83.89
  global_health: 47.5
- step: 579584
  fire_reward: 473.45
  survival_pct: 85.39
  global_health: 46.38
- step: 580608
  fire_reward: 244.55
  survival_pct: 84.09
  global_health: 47.07
- step: 581632
  fire_reward: 340.16
  survival_pct: 84.07
  global_health: 46.23
- step: 582656
  fire_reward: 578.14
  survival_pct: 86.11
  global_health: 48.07
- step: 583680
  fire_reward: 428.38
  survival_pct: 84.65
  global_health: 46.44
- step: 584704
  fire_reward: 166.37
  survival_pct: 83.19
  global_health: 47.17
- step: 585728
  fire_reward: 460.07
  survival_pct: 85.61
  global_health: 47.86
- step: 586752
  fire_reward: -14.85
  survival_pct: 82.17
  global_health: 46.21
- step: 587776
  fire_reward: 526.99
  survival_pct: 85.49
  global_health: 47.67
- step: 588800
  fire_reward: 427.52
  survival_pct: 85.11
  global_health: 47.15
- step: 589824
  fire_reward: 681.62
  survival_pct: 86.67
  global_health: 48.88
- step: 590848
  fire_reward: 232.54
  survival_pct: 83.77
  global_health: 47.43
- step: 591872
  fire_reward: 533.43
  survival_pct: 85.74
  global_health: 48.0
- step: 592896
  fire_reward: 596.38
  survival_pct: 85.98
  global_health: 47.69
- step: 593920
  fire_reward: 469.47
  survival_pct: 85.33
  global_health: 48.11
- step: 594944
  fire_reward: 176.31
  survival_pct: 83.24
  global_health: 47.32
- step: 595968
  fire_reward: 863.75
  survival_pct: 87.13
  global_health: 49.13
- step: 596992
  fire_reward: 672.47
  survival_pct: 86.36
  global_health: 48.25
- step: 598016
  fire_reward: 404.4
  survival_pct: 85.08
  global_health: 47.6
- step: 599040
  fire_reward: 308.93
  survival_pct: 84.44
  global_health: 48.09
- step: 600064
  fire_reward: 140.11
  survival_pct: 82.95
  global_health: 47.19
- step: 601088
  fire_reward: 607.97
  survival_pct: 86.18
  global_health: 48.23
- step: 602112
  fire_reward: 783.45
  survival_pct: 87.22
  global_health: 48.51
- step: 603136
  fire_reward: 429.89
  survival_pct: 85.24
  global_health: 48.1
- step: 604160
  fire_reward: 513.26
  survival_pct: 85.83
  global_health: 46.92
- step: 605184
  fire_reward: 482.53
  survival_pct: 85.15
  global_health: 47.65
- step: 606208
  fire_reward: 336.32
  survival_pct: 83.94
  global_health: 47.17
- step: 607232
  fire_reward: -230.95
  survival_pct: 80.83
  global_health: 45.28
- step: 608256
  fire_reward: 396.12
  survival_pct: 84.63
  global_health: 47.41
- step: 609280
  fire_reward: 500.39
  survival_pct: 85.67
  global_health: 48.2
- step: 610304
  fire_reward: 535.26
  survival_pct: 85.75
  global_health: 48.3
- step: 611328
  fire_reward: 906.38
  survival_pct: 87.54
  global_health: 49.07
- step: 612352
  fire_reward: 512.83
  survival_pct: 85.37
  global_health: 47.93
- step: 613376
  fire_reward: 311.75
  survival_pct: 84.35
  global_health: 48.15
- step: 614400
  fire_reward: 561.01
  survival_pct: 85.9
  global_health: 48.27
- step: 615424
  fire_reward: 575.16
  survival_pct: 85.51
  global_health: 47.6
- step: 616448
  fire_reward: 549.71
  survival_pct: 86.11
  global_health: 48.62
- step: 617472
  fire_reward: 219.33
  survival_pct: 83.71
  global_health: 47.88
- step: 618496
  fire_reward: 237.8
  survival_pct: 84.39
  global_health: 48.6
- step: 619520
  fire_reward: 702.51
  survival_pct: 85.94
  global_health: 48.2
- step: 620544
  fire_reward: 220.09
  survival_pct: 83.41
  global_health: 46.55
- step: 621568
  fire_reward: 21.54
  survival_pct: 83.18
  global_health: 47.98
- step: 622592
  fire_reward: 575.95
  survival_pct: 86.21
  global_health: 49.22
- step: 623616
  fire_reward: 600.3
  survival_pct: 86.36
  global_health: 47.64
- step: 624640
  fire_reward: 18.69
  survival_pct: 82.94
  global_health: 47.11
- step: 625664
  fire_reward: 322.83
  survival_pct: 85.16
  global_health: 47.59
- step: 626688
  fire_reward: 268.72
  survival_pct: 83.91
  global_health: 45.97
- step: 627712
  fire_reward: 294.85
  survival_pct: 84.44
  global_health: 46.76
- step: 628736
  fire_reward: 389.3
  survival_pct: 84.55
  global_health: 46.69
- step: 629760
  fire_reward: 677.8
  survival_pct: 86.9
  global_health: 48.47
- step: 630784
  fire_reward: 453.34
  survival_pct: 84.54
  global_health: 48.0
- step: 631808
  fire_reward: 506.89
  survival_pct: 84.25
  global_health: 46.36
- step: 632832
  fire_reward: 331.72
  survival_pct: 83.83
  global_health: 46.26
- step: 633856
  fire_reward: 457.85
  survival_pct: 85.24
  global_health: 46.98
- step: 634880
  fire_reward: 172.91
  survival_pct: 83.08
  global_health: 46.23
- step: 635904
  fire_reward: 607.62
  survival_pct: 86.27
  global_health: 48.63
- step: 636928
  fire_reward: 186.82
  survival_pct: 83.67
  global_health: 48.27
- step: 637952
  fire_reward: 836.72
  survival_pct: 87.88
  global_health: 49.23
- step: 638976
  fire_reward: 20.04
  survival_pct: 82.83
  global_health: 46.36
- step: 640000
  fire_reward: 1018.95
  survival_pct: 88.6
  global_health: 48.82
- step: 641024
  fire_reward: 70.21
  survival_pct: 83.33
  global_health: 47.73
- step: 642048
  fire_reward: 190.08
  survival_pct: 83.26
  global_health: 46.79
- step: 643072
  fire_reward: 797.31
  survival_pct: 87.87
  global_health: 48.99
- step: 644096
  fire_reward: 162.1
  survival_pct: 83.13
  global_health: 46.45
- step: 645120
  fire_reward: 253.05
  survival_pct: 83.86
  global_health: 47.26
- step: 646144
  fire_reward: 62.19
  survival_pct: 83.17
  global_health: 46.95
- step: 647168
  fire_reward: 696.86
  survival_pct: 87.15
  global_health: 48.99
- step: 648192
  fire_reward: 557.23
  survival_pct: 85.87
  global_health: 47.08
- step: 649216
  fire_reward: 190.68
  survival_pct: 84.05
  global_health: 47.38
- step: 650240
  fire_reward: 531.26
  survival_pct: 86.27
  global_health: 48.13
- step: 651264
  fire_reward: 432.1
  survival_pct: 84.75
  global_health: 47.21
- step: 652288
  fire_reward: 163.04
  survival_pct: 84.09
  global_health: 47.11
- step: 653312
  fire_reward: 445.17
  survival_pct: 85.38
  global_health: 47.76
- step: 654336
  fire_reward: 394.52
  survival_pct: 84.64
  global_health: 46.1
- step: 655360
  fire_reward: 406.04
  survival_pct: 85.61
  global_health: 47.91
- step: 656384
  fire_reward: 447.01
  survival_pct: 85.33
  global_health: 47.62
- step: 657408
  fire_reward: 348.11
  survival_pct: 84.3
  global_health: 46.96
- step: 658432
  fire_reward: 257.33
  survival_pct: 84.39
  global_health: 47.52
- step: 659456
  fire_reward: 476.04
  survival_pct: 85.72
  global_health: 48.32
- step: 660480
  fire_reward: 598.49
  survival_pct: 85.78
  global_health: 47.99
- step: 661504
  fire_reward: 361.25
  survival_pct: 85.25
  global_health: 47.42
- step: 662528
  fire_reward: 342.1
  survival_pct: 85.08
  global_health: 48.14
- step: 663552
  fire_reward: 259.09
  survival_pct: 84.77
  global_health: 46.98
- step: 664576
  fire_reward: 540.23
  survival_pct: 86.0
  global_health: 47.19
- step: 665600
  fire_reward: 427.32
  survival_pct: 84.53
  global_health: 47.56
- step: 666624
  fire_reward: 974.02
  survival_pct: 87.86
  global_health: 47.97
- step: 667648
  fire_reward: 826.97
  survival_pct: 87.67
  global_health: 48.2
- step: 668672
  fire_reward: 293.3
  survival_pct: 84.39
  global_health: 47.14
- step: 669696
  fire_reward: 189.39
  survival_pct: 83.96
  global_health: 47.69
- step: 670720
  fire_reward: 856.22
  survival_pct: 87.46
  global_health: 48.24
- step: 671744
  fire_reward: 438.54
  survival_pct: 85.08
  global_health: 47.41
- step: 672768
  fire_reward: 163.55
  survival_pct: 83.18
  global_health: 46.98
- step: 673792
  fire_reward: 208.01
  survival_pct: 84.17
  global_health: 48.16
- step: 674816
  fire_reward: 767.51
  survival_pct: 87.27
  global_health: 47.95
- step: 675840
  fire_reward: 637.15
  survival_pct: 86.09
  global_health: 48.8
- step: 676864
  fire_reward: 275.76
  survival_pct: 84.2
  global_health: 46.23
- step: 677888
  fire_reward: 561.41
  survival_pct: 86.35
  global_health: 47.94
- step: 678912
  fire_reward: 332.76
  survival_pct: 84.33
  global_health: 48.11
- step: 679936
  fire_reward: 987.18
  survival_pct: 88.47
  global_health: 49.61
- step: 680960
  fire_reward: 317.46
  survival_pct: 84.92
  global_health: 47.72
- step: 681984
  fire_reward: 449.13
  survival_pct: 85.22
  global_health: 47.56
- step: 683008
  fire_reward: 767.79
  survival_pct: 86.53
  global_health: 48.17
- step: 684032
  fire_reward: 439.85
  survival_pct: 85.32
  global_health: 48.11
- step: 685056
  fire_reward: 1016.25
  survival_pct: 88.5
  global_health: 49.97
- step: 686080
  fire_reward: 316.8
  survival_pct: 84.93
  global_health: 47.49
- step: 687104
  fire_reward: 603.92
  survival_pct: 85.75
  global_health: 48.45
- step: 688128
  fire_reward: 639.51
  survival_pct: 86.74
  global_health: 49.58
- step: 689152
  fire_reward: 439.29
  survival_pct: 85.08
  global_health: 46.66
- step: 690176
  fire_reward: 209.02
  survival_pct: 84.76
  global_health: 47.02
- step: 691200
  fire_reward: 263.62
  survival_pct: 84.08
  global_health: 48.58
- step: 692224
  fire_reward: 252.51
  survival_pct: 84.47
  global_health: 46.99
- step: 693248
  fire_reward: 284.8
  survival_pct: 84.42
  global_health: 47.39
- step: 694272
  fire_reward: 465.19
  survival_pct: 85.25
  global_health: 48.24
- step: 695296
  fire_reward: 560.09
  survival_pct: 85.88
  global_health: 47.8
- step: 696320
  fire_reward: 290.38
  survival_pct: 84.58
  global_health: 47.15
- step: 697344
  fire_reward: 567.22
  survival_pct: 86.33
  global_health: 48.4
- step: 698368
  fire_reward: 228.52
  survival_pct: 83.49
  global_health: 46.71
- step: 699392
  fire_reward: 294.25
  survival_pct: 85.0
  global_health: 48.25
- step: 700000
  fire_reward: 1171.04
  survival_pct: 88.75
  global_health: 48.56
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 560000
  window_end_step: 700000
  summaries: 138
  change: 86.57
  change_ci95:
  - -51.524
  - 224.664
  rise: 2670.858
commit: a31544de6a857f0dd3fb2eb9caa1ff4e9c517767
evaluated_at_commit: dba8ef6752f0177da535eec91278ea9a6028ba1e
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
  - arlr
  fires:
  - fire-agent:vs-arlr
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-arlr
    n: 20
    survival_pct: 89.5
    survival_pct_sem: 1.563
    global_health: 51.004
    global_health_sem: 1.047
    fire_deaths: 2.0
    smoke_deaths: 4.3
    difficulty: 2523.338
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
    fire: fire-agent:vs-arlr
    n: 20
    survival_pct: 92.333
    survival_pct_sem: 1.758
    global_health: 54.936
    global_health_sem: 1.173
    fire_deaths: 1.35
    smoke_deaths: 3.25
    difficulty: 2412.32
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
    fire: fire-agent:vs-arlr
    n: 20
    survival_pct: 93.25
    survival_pct_sem: 1.131
    global_health: 55.738
    global_health_sem: 1.032
    fire_deaths: 0.85
    smoke_deaths: 3.2
    difficulty: 2331.117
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
  - strategy: arlr
    fire: fire-agent:vs-arlr
    n: 20
    survival_pct: 79.417
    survival_pct_sem: 2.771
    global_health: 45.342
    global_health_sem: 1.387
    fire_deaths: 5.5
    smoke_deaths: 6.85
    difficulty: 2477.504
  - strategy: arlr
    fire: random
    n: 20
    survival_pct: 68.667
    survival_pct_sem: 4.204
    global_health: 41.355
    global_health_sem: 2.227
    fire_deaths: 7.5
    smoke_deaths: 11.3
    difficulty: 4585.771
shipped_at: '2026-12-24T17:30:48+00:00'
