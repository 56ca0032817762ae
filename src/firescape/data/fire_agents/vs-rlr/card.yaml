format: firescape-fire-agent-card v1
name: vs-rlr
note: 'PPO on eq. 10 against the from-scratch rlr robots (RLR-O, stage 1) on the world
  after 0.2.0: 455,544 robot env steps, 67,306 fire decisions. Trained to 320,000
  env steps (run fa-rlr-s0, main c27797c), not flat there (-225, 95 % -483 to +32,
  bound 354); resumed in a copy (run fa-rlr-s0-long) with --until-flat --max-steps
  700000, which raised the learning rate again. --until-flat stopped it at 343,040
  (-58, -337 to +221) one summary after a not-flat one; trained on with --no-until-flat,
  the verdict flickered (the change over the last fifth wandered from -228 to +225)
  until it was flat at each of the 30 summaries from 424,960 to 454,656 (change -126
  to +88), and the run was stopped there with SIGTERM. The 320,000-step agent is still
  playable as fire-agent:runs/fire/fa-rlr-s0.'
trained_against: rlr
fire_agent:
  file: fire_agent.pt
  sha256: 6c100145a86e4bf0bae979a189cd2f4c62966be36e14cc1dd7e49aaf12a01025
  step: 455544
  decisions: 67306
  source: fa-rlr-s0-long/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-rlr-s0-long
  seed: 0
  env_steps: 455544
  decisions: 67306
  updates: 129
  wall_time_s: 5362.9
  config:
    against: rlr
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
  fire_reward: -3397.24
  survival_pct: 61.11
  global_health: 37.62
- step: 2048
  fire_reward: -2830.84
  survival_pct: 63.92
  global_health: 38.15
- step: 3072
  fire_reward: -1985.5
  survival_pct: 69.41
  global_health: 41.43
- step: 4096
  fire_reward: -2306.59
  survival_pct: 67.56
  global_health: 40.74
- step: 5120
  fire_reward: -1418.63
  survival_pct: 72.87
  global_health: 43.86
- step: 6144
  fire_reward: -2637.88
  survival_pct: 65.83
  global_health: 39.9
- step: 7168
  fire_reward: -2441.26
  survival_pct: 66.49
  global_health: 39.28
- step: 8192
  fire_reward: -422.43
  survival_pct: 78.97
  global_health: 46.03
- step: 9216
  fire_reward: -1534.83
  survival_pct: 72.25
  global_health: 41.99
- step: 10240
  fire_reward: -1981.44
  survival_pct: 69.07
  global_health: 40.5
- step: 11264
  fire_reward: -1373.39
  survival_pct: 74.37
  global_health: 42.34
- step: 12288
  fire_reward: -2268.81
  survival_pct: 67.56
  global_health: 41.17
- step: 13312
  fire_reward: -1761.02
  survival_pct: 70.94
  global_health: 42.95
- step: 14336
  fire_reward: -1585.93
  survival_pct: 71.46
  global_health: 42.18
- step: 15360
  fire_reward: -2056.44
  survival_pct: 69.09
  global_health: 41.26
- step: 16384
  fire_reward: -1981.16
  survival_pct: 69.3
  global_health: 41.55
- step: 17408
  fire_reward: -833.38
  survival_pct: 77.13
  global_health: 45.32
- step: 18432
  fire_reward: -389.03
  survival_pct: 80.1
  global_health: 45.65
- step: 19456
  fire_reward: -1623.65
  survival_pct: 72.06
  global_health: 40.78
- step: 20480
  fire_reward: -1254.94
  survival_pct: 75.1
  global_health: 44.11
- step: 21504
  fire_reward: -858.7
  survival_pct: 76.93
  global_health: 44.04
- step: 22528
  fire_reward: -200.15
  survival_pct: 80.36
  global_health: 46.04
- step: 23552
  fire_reward: -349.57
  survival_pct: 79.58
  global_health: 45.04
- step: 24576
  fire_reward: 214.78
  survival_pct: 83.11
  global_health: 45.2
- step: 25600
  fire_reward: 280.92
  survival_pct: 83.56
  global_health: 46.84
- step: 26624
  fire_reward: -989.88
  survival_pct: 75.29
  global_health: 43.05
- step: 27648
  fire_reward: -1086.04
  survival_pct: 74.61
  global_health: 42.78
- step: 28672
  fire_reward: -342.8
  survival_pct: 80.65
  global_health: 47.12
- step: 29696
  fire_reward: 38.93
  survival_pct: 81.67
  global_health: 45.35
- step: 30720
  fire_reward: -337.61
  survival_pct: 79.12
  global_health: 43.76
- step: 31744
  fire_reward: -180.48
  survival_pct: 80.1
  global_health: 44.27
- step: 32768
  fire_reward: -796.47
  survival_pct: 77.5
  global_health: 45.37
- step: 33792
  fire_reward: -99.1
  survival_pct: 81.67
  global_health: 46.97
- step: 34816
  fire_reward: -213.87
  survival_pct: 80.83
  global_health: 46.75
- step: 35840
  fire_reward: -71.24
  survival_pct: 81.57
  global_health: 46.78
- step: 36864
  fire_reward: -810.97
  survival_pct: 77.26
  global_health: 44.77
- step: 37888
  fire_reward: -154.6
  survival_pct: 80.74
  global_health: 46.03
- step: 38912
  fire_reward: 166.14
  survival_pct: 82.94
  global_health: 47.76
- step: 39936
  fire_reward: 259.45
  survival_pct: 83.33
  global_health: 47.12
- step: 40960
  fire_reward: 263.63
  survival_pct: 83.95
  global_health: 47.33
- step: 41984
  fire_reward: -280.14
  survival_pct: 80.62
  global_health: 46.54
- step: 43008
  fire_reward: -508.9
  survival_pct: 78.89
  global_health: 44.65
- step: 44032
  fire_reward: -173.51
  survival_pct: 82.16
  global_health: 47.89
- step: 45056
  fire_reward: -59.05
  survival_pct: 82.16
  global_health: 46.98
- step: 46080
  fire_reward: -201.53
  survival_pct: 80.24
  global_health: 45.29
- step: 47104
  fire_reward: 52.2
  survival_pct: 83.24
  global_health: 47.23
- step: 48128
  fire_reward: 109.14
  survival_pct: 83.54
  global_health: 48.14
- step: 49152
  fire_reward: 512.37
  survival_pct: 85.09
  global_health: 48.55
- step: 50176
  fire_reward: 229.04
  survival_pct: 82.92
  global_health: 46.13
- step: 51200
  fire_reward: 71.69
  survival_pct: 82.58
  global_health: 46.6
- step: 52224
  fire_reward: 13.15
  survival_pct: 81.85
  global_health: 47.28
- step: 53248
  fire_reward: 194.15
  survival_pct: 82.58
  global_health: 47.25
- step: 54272
  fire_reward: 89.4
  survival_pct: 82.4
  global_health: 46.86
- step: 55296
  fire_reward: -196.35
  survival_pct: 80.45
  global_health: 45.61
- step: 56320
  fire_reward: -618.96
  survival_pct: 77.25
  global_health: 44.19
- step: 57344
  fire_reward: -151.32
  survival_pct: 81.08
  global_health: 46.57
- step: 58368
  fire_reward: 74.86
  survival_pct: 82.22
  global_health: 45.7
- step: 59392
  fire_reward: 24.3
  survival_pct: 82.67
  global_health: 48.0
- step: 60416
  fire_reward: -294.03
  survival_pct: 79.8
  global_health: 44.92
- step: 61440
  fire_reward: 101.25
  survival_pct: 82.16
  global_health: 46.26
- step: 62464
  fire_reward: 144.47
  survival_pct: 82.6
  global_health: 45.66
- step: 63488
  fire_reward: -230.73
  survival_pct: 81.54
  global_health: 47.98
- step: 64512
  fire_reward: 157.63
  survival_pct: 82.75
  global_health: 46.69
- step: 65536
  fire_reward: 38.66
  survival_pct: 82.71
  global_health: 47.68
- step: 66560
  fire_reward: 300.77
  survival_pct: 83.78
  global_health: 47.8
- step: 67584
  fire_reward: -344.5
  survival_pct: 80.22
  global_health: 45.31
- step: 68608
  fire_reward: 265.28
  survival_pct: 83.83
  global_health: 46.73
- step: 69632
  fire_reward: -622.79
  survival_pct: 77.62
  global_health: 44.08
- step: 70656
  fire_reward: -298.62
  survival_pct: 79.47
  global_health: 43.9
- step: 71680
  fire_reward: -35.95
  survival_pct: 80.83
  global_health: 44.9
- step: 72704
  fire_reward: -257.89
  survival_pct: 80.62
  global_health: 45.92
- step: 73728
  fire_reward: 203.87
  survival_pct: 82.56
  global_health: 47.31
- step: 74752
  fire_reward: -530.46
  survival_pct: 78.75
  global_health: 45.95
- step: 75776
  fire_reward: -284.2
  survival_pct: 80.83
  global_health: 45.34
- step: 76800
  fire_reward: -23.0
  survival_pct: 81.98
  global_health: 47.26
- step: 77824
  fire_reward: -166.94
  survival_pct: 80.15
  global_health: 44.31
- step: 78848
  fire_reward: -692.66
  survival_pct: 76.94
  global_health: 43.55
- step: 79872
  fire_reward: 1086.99
  survival_pct: 87.38
  global_health: 47.49
- step: 80896
  fire_reward: -311.22
  survival_pct: 79.64
  global_health: 45.84
- step: 81920
  fire_reward: -181.52
  survival_pct: 80.15
  global_health: 45.78
- step: 82944
  fire_reward: -786.4
  survival_pct: 76.74
  global_health: 43.61
- step: 83968
  fire_reward: -56.54
  survival_pct: 81.93
  global_health: 46.59
- step: 84992
  fire_reward: 334.38
  survival_pct: 82.82
  global_health: 45.97
- step: 86016
  fire_reward: 632.58
  survival_pct: 85.38
  global_health: 48.01
- step: 87040
  fire_reward: -118.14
  survival_pct: 81.39
  global_health: 46.87
- step: 88064
  fire_reward: 525.75
  survival_pct: 84.74
  global_health: 47.39
- step: 89088
  fire_reward: 318.27
  survival_pct: 83.75
  global_health: 46.28
- step: 90112
  fire_reward: 38.25
  survival_pct: 82.44
  global_health: 47.28
- step: 91136
  fire_reward: 235.57
  survival_pct: 82.59
  global_health: 45.38
- step: 92160
  fire_reward: 87.85
  survival_pct: 82.35
  global_health: 45.89
- step: 93184
  fire_reward: -425.51
  survival_pct: 79.36
  global_health: 45.59
- step: 94208
  fire_reward: 118.18
  survival_pct: 82.02
  global_health: 46.67
- step: 95232
  fire_reward: 309.04
  survival_pct: 83.72
  global_health: 47.76
- step: 96256
  fire_reward: -225.24
  survival_pct: 80.42
  global_health: 45.84
- step: 97280
  fire_reward: 208.9
  survival_pct: 83.17
  global_health: 46.32
- step: 98304
  fire_reward: -21.45
  survival_pct: 81.75
  global_health: 46.17
- step: 99328
  fire_reward: 78.18
  survival_pct: 81.96
  global_health: 45.79
- step: 100352
  fire_reward: 120.74
  survival_pct: 81.78
  global_health: 44.94
- step: 101376
  fire_reward: 509.4
  survival_pct: 84.87
  global_health: 48.11
- step: 102400
  fire_reward: 523.33
  survival_pct: 85.0
  global_health: 47.99
- step: 103424
  fire_reward: 135.46
  survival_pct: 83.54
  global_health: 47.98
- step: 104448
  fire_reward: 200.62
  survival_pct: 82.89
  global_health: 47.03
- step: 105472
  fire_reward: 442.0
  survival_pct: 84.31
  global_health: 46.56
- step: 106496
  fire_reward: -197.88
  survival_pct: 80.96
  global_health: 45.31
- step: 107520
  fire_reward: -134.31
  survival_pct: 80.73
  global_health: 44.96
- step: 108544
  fire_reward: 594.09
  survival_pct: 85.78
  global_health: 47.64
- step: 109568
  fire_reward: -2.33
  survival_pct: 81.27
  global_health: 45.1
- step: 110592
  fire_reward: 280.6
  survival_pct: 82.92
  global_health: 46.46
- step: 111616
  fire_reward: -488.33
  survival_pct: 79.05
  global_health: 44.39
- step: 112640
  fire_reward: 677.42
  survival_pct: 86.17
  global_health: 47.43
- step: 113664
  fire_reward: 637.93
  survival_pct: 85.42
  global_health: 47.98
- step: 114688
  fire_reward: -6.52
  survival_pct: 82.19
  global_health: 46.46
- step: 115712
  fire_reward: -559.83
  survival_pct: 78.44
  global_health: 45.5
- step: 116736
  fire_reward: -70.76
  survival_pct: 82.25
  global_health: 47.64
- step: 117760
  fire_reward: -353.18
  survival_pct: 79.65
  global_health: 45.68
- step: 118784
  fire_reward: -107.26
  survival_pct: 80.31
  global_health: 45.22
- step: 119808
  fire_reward: -145.83
  survival_pct: 81.41
  global_health: 46.08
- step: 120832
  fire_reward: -406.57
  survival_pct: 79.58
  global_health: 45.69
- step: 121856
  fire_reward: 545.93
  survival_pct: 85.53
  global_health: 49.02
- step: 122880
  fire_reward: -82.64
  survival_pct: 81.76
  global_health: 46.92
- step: 123904
  fire_reward: -160.87
  survival_pct: 81.76
  global_health: 46.2
- step: 124928
  fire_reward: 68.73
  survival_pct: 82.37
  global_health: 46.3
- step: 125952
  fire_reward: 320.9
  survival_pct: 84.51
  global_health: 47.91
- step: 126976
  fire_reward: 127.22
  survival_pct: 82.6
  global_health: 45.34
- step: 128000
  fire_reward: 165.38
  survival_pct: 82.98
  global_health: 47.96
- step: 129024
  fire_reward: -182.98
  survival_pct: 81.04
  global_health: 46.84
- step: 130048
  fire_reward: -69.1
  survival_pct: 80.98
  global_health: 43.79
- step: 131072
  fire_reward: 563.57
  survival_pct: 85.56
  global_health: 48.38
- step: 132096
  fire_reward: 157.34
  survival_pct: 83.44
  global_health: 46.6
- step: 133120
  fire_reward: 53.6
  survival_pct: 81.79
  global_health: 46.52
- step: 134144
  fire_reward: 453.07
  survival_pct: 84.48
  global_health: 47.47
- step: 135168
  fire_reward: 461.88
  survival_pct: 85.0
  global_health: 48.53
- step: 136192
  fire_reward: 142.46
  survival_pct: 82.26
  global_health: 46.18
- step: 137216
  fire_reward: -772.53
  survival_pct: 76.96
  global_health: 44.8
- step: 138240
  fire_reward: -71.0
  survival_pct: 81.56
  global_health: 47.04
- step: 139264
  fire_reward: -52.36
  survival_pct: 81.81
  global_health: 46.5
- step: 140288
  fire_reward: 6.03
  survival_pct: 82.0
  global_health: 46.69
- step: 141312
  fire_reward: -91.88
  survival_pct: 81.22
  global_health: 45.77
- step: 142336
  fire_reward: -400.67
  survival_pct: 79.17
  global_health: 43.78
- step: 143360
  fire_reward: -78.86
  survival_pct: 81.11
  global_health: 44.62
- step: 144384
  fire_reward: -65.05
  survival_pct: 81.67
  global_health: 45.99
- step: 145408
  fire_reward: -137.92
  survival_pct: 80.38
  global_health: 45.42
- step: 146432
  fire_reward: 223.47
  survival_pct: 82.63
  global_health: 46.93
- step: 147456
  fire_reward: 87.93
  survival_pct: 82.19
  global_health: 47.11
- step: 148480
  fire_reward: -246.28
  survival_pct: 80.51
  global_health: 45.98
- step: 149504
  fire_reward: 403.5
  survival_pct: 84.27
  global_health: 46.72
- step: 150528
  fire_reward: 393.22
  survival_pct: 83.52
  global_health: 47.3
- step: 151552
  fire_reward: 349.51
  survival_pct: 82.89
  global_health: 45.0
- step: 152576
  fire_reward: 409.12
  survival_pct: 84.44
  global_health: 47.57
- step: 153600
  fire_reward: 58.51
  survival_pct: 82.11
  global_health: 47.12
- step: 154624
  fire_reward: 133.32
  survival_pct: 82.89
  global_health: 47.77
- step: 155648
  fire_reward: -549.06
  survival_pct: 78.86
  global_health: 45.23
- step: 156672
  fire_reward: 131.5
  survival_pct: 82.56
  global_health: 45.74
- step: 157696
  fire_reward: -145.03
  survival_pct: 81.18
  global_health: 46.97
- step: 158720
  fire_reward: -56.14
  survival_pct: 81.83
  global_health: 47.59
- step: 159744
  fire_reward: -30.45
  survival_pct: 82.5
  global_health: 47.27
- step: 160768
  fire_reward: -495.14
  survival_pct: 78.04
  global_health: 44.63
- step: 161792
  fire_reward: -64.19
  survival_pct: 81.23
  global_health: 45.72
- step: 162816
  fire_reward: 479.58
  survival_pct: 84.4
  global_health: 47.1
- step: 163840
  fire_reward: 436.84
  survival_pct: 84.52
  global_health: 48.56
- step: 164864
  fire_reward: -128.8
  survival_pct: 80.83
  global_health: 45.95
- step: 165888
  fire_reward: -25.49
  survival_pct: 81.58
  global_health: 46.55
- step: 166912
  fire_reward: -360.44
  survival_pct: 79.78
  global_health: 45.36
- step: 167936
  fire_reward: -175.9
  survival_pct: 79.78
  global_health: 44.28
- step: 168960
  fire_reward: -627.13
  survival_pct: 77.92
  global_health: 45.54
- step: 169984
  fire_reward: 208.59
  survival_pct: 82.59
  global_health: 46.87
- step: 171008
  fire_reward: 128.81
  survival_pct: 82.98
  global_health: 47.97
- step: 172032
  fire_reward: 160.04
  survival_pct: 82.75
  global_health: 46.98
- step: 173056
  fire_reward: -598.98
  survival_pct: 78.53
  global_health: 46.45
- step: 174080
  fire_reward: 103.71
  survival_pct: 81.94
  global_health: 47.13
- step: 175104
  fire_reward: 516.8
  survival_pct: 84.38
  global_health: 48.12
- step: 176128
  fire_reward: 99.43
  survival_pct: 82.78
  global_health: 48.13
- step: 177152
  fire_reward: 614.0
  survival_pct: 84.74
  global_health: 44.9
- step: 178176
  fire_reward: -232.93
  survival_pct: 81.0
  global_health: 46.7
- step: 179200
  fire_reward: 641.04
  survival_pct: 85.71
  global_health: 49.5
- step: 180224
  fire_reward: 58.81
  survival_pct: 82.25
  global_health: 46.67
- step: 181248
  fire_reward: -257.81
  survival_pct: 80.51
  global_health: 46.71
- step: 182272
  fire_reward: 43.58
  survival_pct: 81.58
  global_health: 46.52
- step: 183296
  fire_reward: 504.54
  survival_pct: 84.35
  global_health: 47.52
- step: 184320
  fire_reward: -301.83
  survival_pct: 79.63
  global_health: 44.9
- step: 185344
  fire_reward: 140.51
  survival_pct: 81.77
  global_health: 45.33
- step: 186368
  fire_reward: -106.57
  survival_pct: 81.57
  global_health: 46.85
- step: 187392
  fire_reward: -189.25
  survival_pct: 80.21
  global_health: 45.83
- step: 188416
  fire_reward: 96.38
  survival_pct: 81.57
  global_health: 45.48
- step: 189440
  fire_reward: -25.14
  survival_pct: 82.0
  global_health: 46.58
- step: 190464
  fire_reward: 846.34
  survival_pct: 87.44
  global_health: 46.49
- step: 191488
  fire_reward: 150.6
  survival_pct: 82.3
  global_health: 46.62
- step: 192512
  fire_reward: 286.22
  survival_pct: 83.85
  global_health: 48.42
- step: 193536
  fire_reward: -44.94
  survival_pct: 81.75
  global_health: 46.2
- step: 194560
  fire_reward: -76.28
  survival_pct: 80.31
  global_health: 45.27
- step: 195584
  fire_reward: 266.62
  survival_pct: 83.67
  global_health: 45.93
- step: 196608
  fire_reward: -116.99
  survival_pct: 80.1
  global_health: 44.03
- step: 197632
  fire_reward: 341.2
  survival_pct: 84.06
  global_health: 47.44
- step: 198656
  fire_reward: 429.86
  survival_pct: 84.33
  global_health: 47.08
- step: 199680
  fire_reward: 116.97
  survival_pct: 83.19
  global_health: 47.16
- step: 200704
  fire_reward: 56.13
  survival_pct: 82.54
  global_health: 46.55
- step: 201728
  fire_reward: -624.37
  survival_pct: 78.21
  global_health: 45.77
- step: 202752
  fire_reward: -24.61
  survival_pct: 81.58
  global_health: 45.89
- step: 203776
  fire_reward: 499.87
  survival_pct: 84.64
  global_health: 47.8
- step: 204800
  fire_reward: 181.7
  survival_pct: 83.08
  global_health: 47.76
- step: 205824
  fire_reward: -516.19
  survival_pct: 78.89
  global_health: 45.78
- step: 206848
  fire_reward: -13.2
  survival_pct: 81.9
  global_health: 46.89
- step: 207872
  fire_reward: 623.98
  survival_pct: 85.83
  global_health: 48.32
- step: 208896
  fire_reward: -209.01
  survival_pct: 80.19
  global_health: 44.76
- step: 209920
  fire_reward: -268.49
  survival_pct: 80.09
  global_health: 44.57
- step: 210944
  fire_reward: -590.88
  survival_pct: 78.64
  global_health: 44.23
- step: 211968
  fire_reward: 211.85
  survival_pct: 83.49
  global_health: 47.26
- step: 212992
  fire_reward: -258.98
  survival_pct: 81.0
  global_health: 46.76
- step: 214016
  fire_reward: 212.08
  survival_pct: 84.05
  global_health: 47.02
- step: 215040
  fire_reward: -14.12
  survival_pct: 82.02
  global_health: 46.58
- step: 216064
  fire_reward: 337.9
  survival_pct: 83.63
  global_health: 47.97
- step: 217088
  fire_reward: 146.39
  survival_pct: 82.71
  global_health: 46.73
- step: 218112
  fire_reward: -538.74
  survival_pct: 78.69
  global_health: 45.83
- step: 219136
  fire_reward: 713.74
  survival_pct: 85.95
  global_health: 47.13
- step: 220160
  fire_reward: 323.63
  survival_pct: 84.02
  global_health: 47.8
- step: 221184
  fire_reward: -249.54
  survival_pct: 80.83
  global_health: 46.36
- step: 222208
  fire_reward: -50.05
  survival_pct: 81.67
  global_health: 45.93
- step: 223232
  fire_reward: -97.48
  survival_pct: 81.44
  global_health: 45.35
- step: 224256
  fire_reward: 348.07
  survival_pct: 85.1
  global_health: 48.32
- step: 225280
  fire_reward: -138.09
  survival_pct: 81.32
  global_health: 46.29
- step: 226304
  fire_reward: -447.9
  survival_pct: 79.31
  global_health: 45.06
- step: 227328
  fire_reward: 145.7
  survival_pct: 82.3
  global_health: 45.67
- step: 228352
  fire_reward: 231.18
  survival_pct: 82.74
  global_health: 46.63
- step: 229376
  fire_reward: 411.97
  survival_pct: 84.38
  global_health: 46.77
- step: 230400
  fire_reward: 62.23
  survival_pct: 82.45
  global_health: 47.14
- step: 231424
  fire_reward: 521.22
  survival_pct: 85.37
  global_health: 49.51
- step: 232448
  fire_reward: -43.9
  survival_pct: 81.21
  global_health: 44.16
- step: 233472
  fire_reward: 384.98
  survival_pct: 84.61
  global_health: 47.92
- step: 234496
  fire_reward: 570.66
  survival_pct: 85.29
  global_health: 47.99
- step: 235520
  fire_reward: 364.34
  survival_pct: 84.48
  global_health: 47.73
- step: 236544
  fire_reward: -42.46
  survival_pct: 81.56
  global_health: 46.4
- step: 237568
  fire_reward: 646.89
  survival_pct: 85.46
  global_health: 46.64
- step: 238592
  fire_reward: 231.1
  survival_pct: 82.92
  global_health: 46.85
- step: 239616
  fire_reward: 309.41
  survival_pct: 83.96
  global_health: 46.56
- step: 240640
  fire_reward: 136.5
  survival_pct: 82.69
  global_health: 45.27
- step: 241664
  fire_reward: 220.01
  survival_pct: 83.43
  global_health: 47.29
- step: 242688
  fire_reward: 358.61
  survival_pct: 84.44
  global_health: 47.55
- step: 243712
  fire_reward: 62.22
  survival_pct: 81.76
  global_health: 46.14
- step: 244736
  fire_reward: -519.6
  survival_pct: 78.5
  global_health: 44.44
- step: 245760
  fire_reward: 160.64
  survival_pct: 83.17
  global_health: 47.4
- step: 246784
  fire_reward: -128.15
  survival_pct: 80.71
  global_health: 44.83
- step: 247808
  fire_reward: -0.05
  survival_pct: 82.31
  global_health: 48.11
- step: 248832
  fire_reward: 15.34
  survival_pct: 81.35
  global_health: 44.79
- step: 249856
  fire_reward: -24.94
  survival_pct: 81.5
  global_health: 46.82
- step: 250880
  fire_reward: -249.17
  survival_pct: 80.2
  global_health: 46.27
- step: 251904
  fire_reward: 163.14
  survival_pct: 82.81
  global_health: 47.26
- step: 252928
  fire_reward: -193.71
  survival_pct: 81.67
  global_health: 48.36
- step: 253952
  fire_reward: -85.83
  survival_pct: 81.86
  global_health: 45.05
- step: 254976
  fire_reward: 201.27
  survival_pct: 82.78
  global_health: 47.19
- step: 256000
  fire_reward: 68.98
  survival_pct: 82.55
  global_health: 46.45
- step: 257024
  fire_reward: -18.61
  survival_pct: 81.96
  global_health: 47.03
- step: 258048
  fire_reward: 807.96
  survival_pct: 86.67
  global_health: 47.58
- step: 259072
  fire_reward: 406.94
  survival_pct: 83.89
  global_health: 48.36
- step: 260096
  fire_reward: 293.76
  survival_pct: 83.75
  global_health: 47.41
- step: 261120
  fire_reward: -113.3
  survival_pct: 82.05
  global_health: 48.02
- step: 262144
  fire_reward: 16.36
  survival_pct: 82.11
  global_health: 46.5
- step: 263168
  fire_reward: 168.88
  survival_pct: 82.4
  global_health: 45.7
- step: 264192
  fire_reward: 183.3
  survival_pct: 83.33
  global_health: 47.13
- step: 265216
  fire_reward: 371.95
  survival_pct: 84.74
  global_health: 48.07
- step: 266240
  fire_reward: -60.69
  survival_pct: 82.13
  global_health: 47.42
- step: 267264
  fire_reward: 74.65
  survival_pct: 81.83
  global_health: 45.88
- step: 268288
  fire_reward: -63.9
  survival_pct: 81.97
  global_health: 46.37
- step: 269312
  fire_reward: 270.13
  survival_pct: 82.62
  global_health: 46.33
- step: 270336
  fire_reward: 77.2
  survival_pct: 82.75
  global_health: 47.58
- step: 271360
  fire_reward: 362.86
  survival_pct: 83.15
  global_health: 45.93
- step: 272384
  fire_reward: -49.27
  survival_pct: 81.35
  global_health: 44.88
- step: 273408
  fire_reward: 240.59
  survival_pct: 83.06
  global_health: 46.2
- step: 274432
  fire_reward: 355.21
  survival_pct: 84.41
  global_health: 48.65
- step: 275456
  fire_reward: 566.33
  survival_pct: 85.11
  global_health: 48.48
- step: 276480
  fire_reward: 665.78
  survival_pct: 86.03
  global_health: 48.72
- step: 277504
  fire_reward: 44.28
  survival_pct: 81.94
  global_health: 46.8
- step: 278528
  fire_reward: -6.19
  survival_pct: 81.37
  global_health: 44.33
- step: 279552
  fire_reward: 9.05
  survival_pct: 82.22
  global_health: 46.66
- step: 280576
  fire_reward: 124.23
  survival_pct: 82.02
  global_health: 45.55
- step: 281600
  fire_reward: -126.58
  survival_pct: 81.35
  global_health: 47.25
- step: 282624
  fire_reward: 61.85
  survival_pct: 82.44
  global_health: 46.22
- step: 283648
  fire_reward: -283.85
  survival_pct: 80.44
  global_health: 45.9
- step: 284672
  fire_reward: 593.89
  survival_pct: 85.21
  global_health: 48.76
- step: 285696
  fire_reward: 329.27
  survival_pct: 83.89
  global_health: 46.89
- step: 286720
  fire_reward: 167.02
  survival_pct: 82.62
  global_health: 46.47
- step: 287744
  fire_reward: 214.95
  survival_pct: 83.33
  global_health: 47.47
- step: 288768
  fire_reward: 211.26
  survival_pct: 82.22
  global_health: 45.11
- step: 289792
  fire_reward: 39.33
  survival_pct: 81.37
  global_health: 45.48
- step: 290816
  fire_reward: 45.36
  survival_pct: 82.3
  global_health: 45.88
- step: 291840
  fire_reward: -55.8
  survival_pct: 82.08
  global_health: 47.12
- step: 292864
  fire_reward: 564.01
  survival_pct: 85.73
  global_health: 47.46
- step: 293888
  fire_reward: 111.2
  survival_pct: 82.72
  global_health: 46.4
- step: 294912
  fire_reward: -6.7
  survival_pct: 81.56
  global_health: 45.61
- step: 295936
  fire_reward: 557.54
  survival_pct: 84.84
  global_health: 45.9
- step: 296960
  fire_reward: 905.26
  survival_pct: 87.22
  global_health: 49.3
- step: 297984
  fire_reward: 231.62
  survival_pct: 83.33
  global_health: 48.11
- step: 299008
  fire_reward: -80.71
  survival_pct: 81.47
  global_health: 45.4
- step: 300032
  fire_reward: 241.05
  survival_pct: 83.24
  global_health: 46.8
- step: 301056
  fire_reward: 449.21
  survival_pct: 85.09
  global_health: 48.2
- step: 302080
  fire_reward: 513.8
  survival_pct: 85.58
  global_health: 47.94
- step: 303104
  fire_reward: 533.01
  survival_pct: 85.74
  global_health: 49.17
- step: 304128
  fire_reward: 187.88
  survival_pct: 83.73
  global_health: 47.98
- step: 305152
  fire_reward: -615.42
  survival_pct: 78.06
  global_health: 44.83
- step: 306176
  fire_reward: -3.99
  survival_pct: 81.94
  global_health: 45.35
- step: 307200
  fire_reward: -194.03
  survival_pct: 80.78
  global_health: 45.97
- step: 308224
  fire_reward: -135.67
  survival_pct: 81.39
  global_health: 47.4
- step: 309248
  fire_reward: 150.92
  survival_pct: 83.42
  global_health: 46.94
- step: 310272
  fire_reward: 554.35
  survival_pct: 85.44
  global_health: 47.25
- step: 311296
  fire_reward: 378.02
  survival_pct: 83.61
  global_health: 45.86
- step: 312320
  fire_reward: -201.05
  survival_pct: 80.74
  global_health: 46.22
- step: 313344
  fire_reward: -242.85
  survival_pct: 80.89
  global_health: 46.23
- step: 314368
  fire_reward: -684.63
  survival_pct: 77.86
  global_health: 44.3
- step: 315392
  fire_reward: 341.01
  survival_pct: 83.63
  global_health: 46.71
- step: 316416
  fire_reward: 265.94
  survival_pct: 82.72
  global_health: 46.63
- step: 317440
  fire_reward: -436.47
  survival_pct: 78.86
  global_health: 43.39
- step: 318464
  fire_reward: -105.01
  survival_pct: 81.4
  global_health: 46.69
- step: 319488
  fire_reward: -278.23
  survival_pct: 79.8
  global_health: 46.05
- step: 320000
  fire_reward: 112.68
  survival_pct: 82.5
  global_health: 48.43
- step: 320512
  fire_reward: -1014.88
  survival_pct: 74.33
  global_health: 41.87
- step: 321536
  fire_reward: 205.34
  survival_pct: 82.92
  global_health: 46.74
- step: 322560
  fire_reward: -121.79
  survival_pct: 80.79
  global_health: 45.86
- step: 323584
  fire_reward: 136.5
  survival_pct: 83.04
  global_health: 47.67
- step: 324608
  fire_reward: 292.92
  survival_pct: 83.82
  global_health: 46.15
- step: 325632
  fire_reward: 281.46
  survival_pct: 82.94
  global_health: 45.46
- step: 326656
  fire_reward: 666.81
  survival_pct: 85.98
  global_health: 46.98
- step: 327680
  fire_reward: 337.08
  survival_pct: 83.69
  global_health: 46.69
- step: 328704
  fire_reward: 701.79
  survival_pct: 85.65
  global_health: 48.15
- step: 329728
  fire_reward: 137.58
  survival_pct: 82.25
  global_health: 44.83
- step: 330752
  fire_reward: 291.28
  survival_pct: 83.97
  global_health: 47.45
- step: 331776
  fire_reward: -84.39
  survival_pct: 80.87
  global_health: 44.84
- step: 332800
  fire_reward: 446.5
  survival_pct: 84.71
  global_health: 47.72
- step: 333824
  fire_reward: 139.55
  survival_pct: 83.15
  global_health: 48.16
- step: 334848
  fire_reward: -234.41
  survival_pct: 80.51
  global_health: 45.74
- step: 335872
  fire_reward: 97.16
  survival_pct: 82.54
  global_health: 46.02
- step: 336896
  fire_reward: 208.94
  survival_pct: 82.98
  global_health: 47.03
- step: 337920
  fire_reward: 275.18
  survival_pct: 83.82
  global_health: 47.53
- step: 338944
  fire_reward: 171.1
  survival_pct: 82.83
  global_health: 46.33
- step: 339968
  fire_reward: 409.6
  survival_pct: 84.44
  global_health: 47.31
- step: 340992
  fire_reward: 25.72
  survival_pct: 81.86
  global_health: 47.28
- step: 342016
  fire_reward: 300.46
  survival_pct: 84.06
  global_health: 47.34
- step: 343040
  fire_reward: 420.85
  survival_pct: 84.17
  global_health: 47.45
- step: 344064
  fire_reward: 476.7
  survival_pct: 84.9
  global_health: 48.33
- step: 345088
  fire_reward: -19.67
  survival_pct: 81.48
  global_health: 46.13
- step: 346112
  fire_reward: 651.5
  survival_pct: 86.0
  global_health: 48.15
- step: 347136
  fire_reward: 465.23
  survival_pct: 84.58
  global_health: 46.87
- step: 348160
  fire_reward: 341.37
  survival_pct: 83.75
  global_health: 45.82
- step: 349184
  fire_reward: 124.62
  survival_pct: 82.98
  global_health: 46.69
- step: 350208
  fire_reward: 332.46
  survival_pct: 84.12
  global_health: 47.73
- step: 351232
  fire_reward: 11.59
  survival_pct: 82.04
  global_health: 46.15
- step: 352256
  fire_reward: -165.99
  survival_pct: 81.3
  global_health: 45.78
- step: 353280
  fire_reward: 36.51
  survival_pct: 82.4
  global_health: 46.08
- step: 354304
  fire_reward: 288.07
  survival_pct: 83.07
  global_health: 46.95
- step: 355328
  fire_reward: 137.53
  survival_pct: 83.06
  global_health: 47.39
- step: 356352
  fire_reward: 414.65
  survival_pct: 85.0
  global_health: 48.98
- step: 357376
  fire_reward: 201.13
  survival_pct: 83.33
  global_health: 47.14
- step: 358400
  fire_reward: -219.87
  survival_pct: 81.27
  global_health: 45.57
- step: 359424
  fire_reward: 284.59
  survival_pct: 83.08
  global_health: 47.22
- step: 360448
  fire_reward: 770.34
  survival_pct: 86.07
  global_health: 47.73
- step: 361472
  fire_reward: 128.92
  survival_pct: 83.11
  global_health: 47.07
- step: 362496
  fire_reward: 733.61
  survival_pct: 86.05
  global_health: 47.84
- step: 363520
  fire_reward: 53.52
  survival_pct: 82.26
  global_health: 46.29
- step: 364544
  fire_reward: 363.48
  survival_pct: 83.79
  global_health: 46.97
- step: 365568
  fire_reward: 98.47
  survival_pct: 82.92
  global_health: 47.04
- step: 366592
  fire_reward: -97.21
  survival_pct: 81.15
  global_health: 45.75
- step: 367616
  fire_reward: 317.32
  survival_pct: 83.95
  global_health: 45.84
- step: 368640
  fire_reward: 190.93
  survival_pct: 83.07
  global_health: 47.05
- step: 369664
  fire_reward: 18.1
  survival_pct: 81.86
  global_health: 45.96
- step: 370688
  fire_reward: 461.95
  survival_pct: 84.0
  global_health: 46.94
- step: 371712
  fire_reward: -20.15
  survival_pct: 82.04
  global_health: 46.44
- step: 372736
  fire_reward: -316.18
  survival_pct: 80.07
  global_health: 45.39
- step: 373760
  fire_reward: 141.28
  survival_pct: 81.83
  global_health: 45.85
- step: 374784
  fire_reward: -25.44
  survival_pct: 81.76
  global_health: 46.89
- step: 375808
  fire_reward: -16.29
  survival_pct: 81.85
  global_health: 46.34
- step: 376832
  fire_reward: -11.75
  survival_pct: 82.06
  global_health: 46.6
- step: 377856
  fire_reward: -157.33
  survival_pct: 80.32
  global_health: 45.1
- step: 378880
  fire_reward: 127.3
  survival_pct: 82.02
  global_health: 44.67
- step: 379904
  fire_reward: 495.76
  survival_pct: 84.77
  global_health: 46.55
- step: 380928
  fire_reward: 230.6
  survival_pct: 83.42
  global_health: 46.62
- step: 381952
  fire_reward: -92.37
  survival_pct: 82.06
  global_health: 45.93
- step: 382976
  fire_reward: -70.07
  survival_pct: 82.22
  global_health: 45.62
- step: 384000
  fire_reward: 407.86
  survival_pct: 84.3
  global_health: 46.73
- step: 385024
  fire_reward: 192.61
  survival_pct: 83.33
  global_health: 47.71
- step: 386048
  fire_reward: -234.32
  survival_pct: 81.14
  global_health: 46.59
- step: 387072
  fire_reward: 364.74
  survival_pct: 84.55
  global_health: 48.42
- step: 388096
  fire_reward: 73.09
  survival_pct: 82.54
  global_health: 46.38
- step: 389120
  fire_reward: 435.56
  survival_pct: 85.18
  global_health: 48.02
- step: 390144
  fire_reward: 709.48
  survival_pct: 86.3
  global_health: 48.99
- step: 391168
  fire_reward: -24.48
  survival_pct: 81.45
  global_health: 45.12
- step: 392192
  fire_reward: 385.96
  survival_pct: 84.22
  global_health: 47.63
- step: 393216
  fire_reward: 737.12
  survival_pct: 86.67
  global_health: 48.81
- step: 394240
  fire_reward: -26.49
  survival_pct: 81.75
  global_health: 46.07
- step: 395264
  fire_reward: -471.45
  survival_pct: 78.75
  global_health: 44.17
- step: 396288
  fire_reward: 108.1
  survival_pct: 82.31
  global_health: 47.01
- step: 397312
  fire_reward: 241.73
  survival_pct: 83.0
  global_health: 47.13
- step: 398336
  fire_reward: -212.04
  survival_pct: 81.22
  global_health: 46.01
- step: 399360
  fire_reward: 80.07
  survival_pct: 82.75
  global_health: 47.18
- step: 400384
  fire_reward: -106.0
  survival_pct: 81.23
  global_health: 46.0
- step: 401408
  fire_reward: 137.89
  survival_pct: 83.0
  global_health: 47.92
- step: 402432
  fire_reward: 42.37
  survival_pct: 81.74
  global_health: 44.16
- step: 403456
  fire_reward: 475.09
  survival_pct: 85.23
  global_health: 47.51
- step: 404480
  fire_reward: -65.11
  survival_pct: 82.04
  global_health: 46.75
- step: 405504
  fire_reward: 457.34
  survival_pct: 84.71
  global_health: 47.82
- step: 406528
  fire_reward: -296.64
  survival_pct: 80.45
  global_health: 45.86
- step: 407552
  fire_reward: -85.72
  survival_pct: 81.58
  global_health: 46.93
- step: 408576
  fire_reward: -249.81
  survival_pct: 80.74
  global_health: 46.65
- step: 409600
  fire_reward: 114.71
  survival_pct: 83.06
  global_health: 46.36
- step: 410624
  fire_reward: -163.89
  survival_pct: 81.84
  global_health: 45.69
- step: 411648
  fire_reward: 235.09
  survival_pct: 83.48
  global_health: 46.23
- step: 412672
  fire_reward: -69.38
  survival_pct: 81.23
  global_health: 45.66
- step: 413696
  fire_reward: 44.19
  survival_pct: 82.86
  global_health: 47.11
- step: 414720
  fire_reward: 548.38
  survival_pct: 85.56
  global_health: 47.87
- step: 415744
  fire_reward: -38.31
  survival_pct: 81.44
  global_health: 46.39
- step: 416768
  fire_reward: 139.81
  survival_pct: 83.02
  global_health: 45.78
- step: 417792
  fire_reward: 325.24
  survival_pct: 84.17
  global_health: 47.64
- step: 418816
  fire_reward: 195.33
  survival_pct: 82.81
  global_health: 45.02
- step: 419840
  fire_reward: 213.65
  survival_pct: 83.02
  global_health: 45.55
- step: 420864
  fire_reward: -7.07
  survival_pct: 81.79
  global_health: 45.6
- step: 421888
  fire_reward: 257.5
  survival_pct: 83.52
  global_health: 46.47
- step: 422912
  fire_reward: 235.99
  survival_pct: 84.03
  global_health: 48.66
- step: 423936
  fire_reward: 194.1
  survival_pct: 83.13
  global_health: 47.34
- step: 424960
  fire_reward: 716.99
  survival_pct: 86.57
  global_health: 48.79
- step: 425984
  fire_reward: 510.12
  survival_pct: 84.93
  global_health: 47.34
- step: 427008
  fire_reward: 704.14
  survival_pct: 86.11
  global_health: 47.89
- step: 428032
  fire_reward: 344.68
  survival_pct: 84.42
  global_health: 47.07
- step: 429056
  fire_reward: -25.71
  survival_pct: 82.38
  global_health: 46.45
- step: 430080
  fire_reward: 746.95
  survival_pct: 86.76
  global_health: 48.83
- step: 431104
  fire_reward: 131.57
  survival_pct: 83.11
  global_health: 46.58
- step: 432128
  fire_reward: -314.06
  survival_pct: 80.1
  global_health: 43.93
- step: 433152
  fire_reward: 456.48
  survival_pct: 85.1
  global_health: 48.0
- step: 434176
  fire_reward: 637.6
  survival_pct: 85.95
  global_health: 48.12
- step: 435200
  fire_reward: 165.52
  survival_pct: 82.92
  global_health: 47.93
- step: 436224
  fire_reward: 34.89
  survival_pct: 82.55
  global_health: 47.86
- step: 437248
  fire_reward: -354.03
  survival_pct: 80.08
  global_health: 45.47
- step: 438272
  fire_reward: -259.29
  survival_pct: 80.1
  global_health: 43.26
- step: 439296
  fire_reward: 238.47
  survival_pct: 83.77
  global_health: 47.1
- step: 440320
  fire_reward: -365.88
  survival_pct: 80.64
  global_health: 46.09
- step: 441344
  fire_reward: 210.77
  survival_pct: 84.27
  global_health: 47.97
- step: 442368
  fire_reward: 295.83
  survival_pct: 83.89
  global_health: 47.95
- step: 443392
  fire_reward: 91.43
  survival_pct: 83.02
  global_health: 47.68
- step: 444416
  fire_reward: -282.77
  survival_pct: 79.92
  global_health: 45.58
- step: 445440
  fire_reward: 635.58
  survival_pct: 85.87
  global_health: 47.82
- step: 446464
  fire_reward: 364.82
  survival_pct: 84.44
  global_health: 47.59
- step: 447488
  fire_reward: 56.66
  survival_pct: 83.15
  global_health: 47.71
- step: 448512
  fire_reward: -107.64
  survival_pct: 80.83
  global_health: 45.81
- step: 449536
  fire_reward: -20.79
  survival_pct: 81.96
  global_health: 45.85
- step: 450560
  fire_reward: 471.49
  survival_pct: 84.82
  global_health: 46.89
- step: 451584
  fire_reward: 687.85
  survival_pct: 85.74
  global_health: 47.45
- step: 452608
  fire_reward: -387.04
  survival_pct: 80.0
  global_health: 45.02
- step: 453632
  fire_reward: 344.34
  survival_pct: 84.06
  global_health: 46.87
- step: 454656
  fire_reward: -194.25
  survival_pct: 80.56
  global_health: 45.9
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 363724
  window_end_step: 454656
  summaries: 89
  change: 53.265
  change_ci95:
  - -160.039
  - 266.569
  rise: 3537.413
commit: 6a3f5bf7a9712dfa2a6ebf7f81e464ba9e69c088
evaluated_at_commit: 6a3f5bf7a9712dfa2a6ebf7f81e464ba9e69c088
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
  - rlr
  fires:
  - fire-agent:vs-rlr
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-rlr
    n: 20
    survival_pct: 89.917
    survival_pct_sem: 1.468
    global_health: 50.852
    global_health_sem: 1.069
    fire_deaths: 1.75
    smoke_deaths: 4.3
    difficulty: 2381.461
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
    fire: fire-agent:vs-rlr
    n: 20
    survival_pct: 90.5
    survival_pct_sem: 1.685
    global_health: 53.839
    global_health_sem: 1.185
    fire_deaths: 1.8
    smoke_deaths: 3.9
    difficulty: 2147.051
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
    fire: fire-agent:vs-rlr
    n: 20
    survival_pct: 92.0
    survival_pct_sem: 1.219
    global_health: 54.735
    global_health_sem: 1.11
    fire_deaths: 1.45
    smoke_deaths: 3.35
    difficulty: 2236.9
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
  - strategy: rlr
    fire: fire-agent:vs-rlr
    n: 20
    survival_pct: 79.667
    survival_pct_sem: 2.312
    global_health: 45.909
    global_health_sem: 1.109
    fire_deaths: 5.5
    smoke_deaths: 6.7
    difficulty: 2365.896
  - strategy: rlr
    fire: random
    n: 20
    survival_pct: 68.417
    survival_pct_sem: 4.229
    global_health: 40.74
    global_health_sem: 2.16
    fire_deaths: 10.2
    smoke_deaths: 8.75
    difficulty: 4548.767
shipped_at: '2026-12-24T16:12:56+00:00'
