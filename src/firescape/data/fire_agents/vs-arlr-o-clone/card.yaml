format: firescape-fire-agent-card v1
name: vs-arlr-o-clone
note: 'PPO on eq. 10 against the arlr-o-clone robots (ARLR-O''s robots cloned from
  the planner, the shipped clone) on the world after 0.2.0: 296,960 robot env steps,
  42,927 fire decisions, trained with --until-flat (max 700,000) and stopped at the
  first summary where the card''s plateau test called its reward curve flat (change
  -1, 95 % -107 to +105, bound 112: at its bound, so the verdict may flicker as vs-rlr-o-clone''s
  does). Its rise is small because its first summary was high (911) before the reward
  fell to about -700 and rose to about 2,000. Trained against arlr-o-clone for the
  cross-play test of ARLR-O-clone against RLR-O-clone.'
trained_against: arlr-o-clone
fire_agent:
  file: fire_agent.pt
  sha256: a47fb7a5c0e71d40e8ea3f82722e7a051b8b97700e8050d266d714acc4bd19a3
  step: 296960
  decisions: 42927
  source: fa-arlr-o-clone-s0/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-arlr-o-clone-s0
  seed: 0
  env_steps: 296960
  decisions: 42927
  updates: 83
  wall_time_s: 1431.3
  config:
    against: arlr-o-clone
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
  fire_reward: 911.19
  survival_pct: 88.81
  global_health: 52.26
- step: 2048
  fire_reward: -318.04
  survival_pct: 81.25
  global_health: 50.29
- step: 3072
  fire_reward: -54.66
  survival_pct: 83.21
  global_health: 51.17
- step: 4096
  fire_reward: -1008.77
  survival_pct: 77.78
  global_health: 48.92
- step: 5120
  fire_reward: 619.82
  survival_pct: 88.1
  global_health: 54.3
- step: 6144
  fire_reward: 111.88
  survival_pct: 83.95
  global_health: 51.98
- step: 7168
  fire_reward: 351.51
  survival_pct: 85.49
  global_health: 51.51
- step: 8192
  fire_reward: -1150.15
  survival_pct: 74.85
  global_health: 45.1
- step: 9216
  fire_reward: 435.99
  survival_pct: 86.4
  global_health: 52.49
- step: 10240
  fire_reward: 1191.89
  survival_pct: 91.47
  global_health: 54.53
- step: 11264
  fire_reward: 234.46
  survival_pct: 84.33
  global_health: 50.77
- step: 12288
  fire_reward: 751.22
  survival_pct: 88.21
  global_health: 53.71
- step: 13312
  fire_reward: -694.26
  survival_pct: 78.82
  global_health: 48.48
- step: 14336
  fire_reward: 566.71
  survival_pct: 87.92
  global_health: 53.66
- step: 15360
  fire_reward: -205.45
  survival_pct: 81.78
  global_health: 49.19
- step: 16384
  fire_reward: 544.52
  survival_pct: 86.39
  global_health: 52.41
- step: 17408
  fire_reward: 939.4
  survival_pct: 89.17
  global_health: 52.6
- step: 18432
  fire_reward: 460.1
  survival_pct: 85.78
  global_health: 51.09
- step: 19456
  fire_reward: 513.05
  survival_pct: 85.95
  global_health: 51.96
- step: 20480
  fire_reward: 825.86
  survival_pct: 88.67
  global_health: 52.11
- step: 21504
  fire_reward: 1097.67
  survival_pct: 90.26
  global_health: 55.06
- step: 22528
  fire_reward: 325.86
  survival_pct: 85.2
  global_health: 51.11
- step: 23552
  fire_reward: 838.49
  survival_pct: 89.88
  global_health: 54.79
- step: 24576
  fire_reward: 885.76
  survival_pct: 88.96
  global_health: 53.39
- step: 25600
  fire_reward: 1200.36
  survival_pct: 90.93
  global_health: 54.02
- step: 26624
  fire_reward: 978.21
  survival_pct: 87.94
  global_health: 52.72
- step: 27648
  fire_reward: 1488.09
  survival_pct: 92.5
  global_health: 54.09
- step: 28672
  fire_reward: 1477.71
  survival_pct: 92.02
  global_health: 53.81
- step: 29696
  fire_reward: 1427.02
  survival_pct: 91.87
  global_health: 54.25
- step: 30720
  fire_reward: 669.88
  survival_pct: 87.56
  global_health: 53.26
- step: 31744
  fire_reward: 1559.9
  survival_pct: 92.37
  global_health: 53.74
- step: 32768
  fire_reward: 1769.51
  survival_pct: 94.08
  global_health: 54.81
- step: 33792
  fire_reward: 1519.53
  survival_pct: 92.45
  global_health: 54.69
- step: 34816
  fire_reward: 1645.67
  survival_pct: 94.05
  global_health: 55.85
- step: 35840
  fire_reward: 1661.85
  survival_pct: 92.67
  global_health: 54.09
- step: 36864
  fire_reward: 1537.31
  survival_pct: 92.94
  global_health: 54.9
- step: 37888
  fire_reward: 1703.93
  survival_pct: 93.21
  global_health: 54.45
- step: 38912
  fire_reward: 1770.04
  survival_pct: 94.35
  global_health: 55.29
- step: 39936
  fire_reward: 798.12
  survival_pct: 88.98
  global_health: 53.96
- step: 40960
  fire_reward: 1723.62
  survival_pct: 93.86
  global_health: 54.97
- step: 41984
  fire_reward: 1548.79
  survival_pct: 93.46
  global_health: 55.94
- step: 43008
  fire_reward: 1994.26
  survival_pct: 95.49
  global_health: 56.51
- step: 44032
  fire_reward: 1566.97
  survival_pct: 93.61
  global_health: 56.09
- step: 45056
  fire_reward: 1409.26
  survival_pct: 91.47
  global_health: 54.82
- step: 46080
  fire_reward: 1916.43
  survival_pct: 94.92
  global_health: 56.24
- step: 47104
  fire_reward: 1959.44
  survival_pct: 95.56
  global_health: 56.47
- step: 48128
  fire_reward: 1504.1
  survival_pct: 92.4
  global_health: 55.17
- step: 49152
  fire_reward: 1724.79
  survival_pct: 95.11
  global_health: 56.36
- step: 50176
  fire_reward: 2110.29
  survival_pct: 96.25
  global_health: 56.21
- step: 51200
  fire_reward: 1869.18
  survival_pct: 95.0
  global_health: 56.28
- step: 52224
  fire_reward: 2090.15
  survival_pct: 95.76
  global_health: 55.24
- step: 53248
  fire_reward: 2136.74
  survival_pct: 96.94
  global_health: 56.94
- step: 54272
  fire_reward: 2009.19
  survival_pct: 95.4
  global_health: 56.25
- step: 55296
  fire_reward: 1929.97
  survival_pct: 95.1
  global_health: 56.4
- step: 56320
  fire_reward: 1905.84
  survival_pct: 94.88
  global_health: 55.33
- step: 57344
  fire_reward: 1896.56
  survival_pct: 94.61
  global_health: 55.93
- step: 58368
  fire_reward: 1896.81
  survival_pct: 94.39
  global_health: 55.41
- step: 59392
  fire_reward: 2027.2
  survival_pct: 95.38
  global_health: 55.83
- step: 60416
  fire_reward: 1979.34
  survival_pct: 95.25
  global_health: 55.32
- step: 61440
  fire_reward: 1839.5
  survival_pct: 95.2
  global_health: 54.9
- step: 62464
  fire_reward: 1981.53
  survival_pct: 95.44
  global_health: 56.29
- step: 63488
  fire_reward: 1781.28
  survival_pct: 94.56
  global_health: 55.66
- step: 64512
  fire_reward: 2167.42
  survival_pct: 95.83
  global_health: 55.65
- step: 65536
  fire_reward: 1797.32
  survival_pct: 95.49
  global_health: 56.34
- step: 66560
  fire_reward: 1344.58
  survival_pct: 91.15
  global_health: 54.18
- step: 67584
  fire_reward: 1820.32
  survival_pct: 94.63
  global_health: 56.65
- step: 68608
  fire_reward: 2057.32
  survival_pct: 96.37
  global_health: 57.11
- step: 69632
  fire_reward: 2086.57
  survival_pct: 96.08
  global_health: 55.8
- step: 70656
  fire_reward: 2068.68
  survival_pct: 95.93
  global_health: 54.74
- step: 71680
  fire_reward: 1607.88
  survival_pct: 94.41
  global_health: 55.36
- step: 72704
  fire_reward: 1952.3
  survival_pct: 94.81
  global_health: 55.39
- step: 73728
  fire_reward: 1991.57
  survival_pct: 95.67
  global_health: 56.2
- step: 74752
  fire_reward: 2156.32
  survival_pct: 96.0
  global_health: 56.22
- step: 75776
  fire_reward: 2105.98
  survival_pct: 95.92
  global_health: 55.34
- step: 76800
  fire_reward: 1811.96
  survival_pct: 94.58
  global_health: 55.81
- step: 77824
  fire_reward: 1976.66
  survival_pct: 95.0
  global_health: 55.62
- step: 78848
  fire_reward: 1950.73
  survival_pct: 95.1
  global_health: 55.56
- step: 79872
  fire_reward: 1886.47
  survival_pct: 95.46
  global_health: 55.86
- step: 80896
  fire_reward: 1932.38
  survival_pct: 95.1
  global_health: 55.73
- step: 81920
  fire_reward: 2069.04
  survival_pct: 95.98
  global_health: 56.2
- step: 82944
  fire_reward: 2009.12
  survival_pct: 95.56
  global_health: 55.5
- step: 83968
  fire_reward: 2188.3
  survival_pct: 96.67
  global_health: 56.35
- step: 84992
  fire_reward: 1998.51
  survival_pct: 95.96
  global_health: 56.46
- step: 86016
  fire_reward: 2141.38
  survival_pct: 96.02
  global_health: 55.04
- step: 87040
  fire_reward: 2164.13
  survival_pct: 96.58
  global_health: 56.13
- step: 88064
  fire_reward: 2128.36
  survival_pct: 96.44
  global_health: 56.77
- step: 89088
  fire_reward: 1875.7
  survival_pct: 95.0
  global_health: 55.23
- step: 90112
  fire_reward: 2200.54
  survival_pct: 97.28
  global_health: 57.09
- step: 91136
  fire_reward: 1806.95
  survival_pct: 95.33
  global_health: 56.16
- step: 92160
  fire_reward: 2058.39
  survival_pct: 95.4
  global_health: 54.8
- step: 93184
  fire_reward: 1930.58
  survival_pct: 95.09
  global_health: 54.27
- step: 94208
  fire_reward: 1899.81
  survival_pct: 94.91
  global_health: 54.88
- step: 95232
  fire_reward: 2065.62
  survival_pct: 96.0
  global_health: 56.22
- step: 96256
  fire_reward: 2195.45
  survival_pct: 96.76
  global_health: 56.64
- step: 97280
  fire_reward: 1855.09
  survival_pct: 95.49
  global_health: 56.34
- step: 98304
  fire_reward: 1899.68
  survival_pct: 95.29
  global_health: 55.84
- step: 99328
  fire_reward: 2056.51
  survival_pct: 96.32
  global_health: 56.21
- step: 100352
  fire_reward: 1838.11
  survival_pct: 95.65
  global_health: 56.16
- step: 101376
  fire_reward: 2019.25
  survival_pct: 96.04
  global_health: 57.31
- step: 102400
  fire_reward: 1987.68
  survival_pct: 95.6
  global_health: 56.22
- step: 103424
  fire_reward: 1955.91
  survival_pct: 95.26
  global_health: 55.29
- step: 104448
  fire_reward: 2081.33
  survival_pct: 96.3
  global_health: 56.69
- step: 105472
  fire_reward: 2096.22
  survival_pct: 96.25
  global_health: 55.98
- step: 106496
  fire_reward: 2040.76
  survival_pct: 95.63
  global_health: 55.78
- step: 107520
  fire_reward: 1877.01
  survival_pct: 94.58
  global_health: 55.39
- step: 108544
  fire_reward: 1796.3
  survival_pct: 94.91
  global_health: 55.91
- step: 109568
  fire_reward: 1936.72
  survival_pct: 95.78
  global_health: 56.09
- step: 110592
  fire_reward: 2075.58
  survival_pct: 95.98
  global_health: 56.09
- step: 111616
  fire_reward: 2111.32
  survival_pct: 96.08
  global_health: 56.85
- step: 112640
  fire_reward: 1998.67
  survival_pct: 95.56
  global_health: 56.86
- step: 113664
  fire_reward: 1714.48
  survival_pct: 94.9
  global_health: 56.46
- step: 114688
  fire_reward: 2019.32
  survival_pct: 95.49
  global_health: 56.34
- step: 115712
  fire_reward: 1985.5
  survival_pct: 95.29
  global_health: 54.32
- step: 116736
  fire_reward: 1815.22
  survival_pct: 94.9
  global_health: 54.92
- step: 117760
  fire_reward: 1929.51
  survival_pct: 95.35
  global_health: 56.22
- step: 118784
  fire_reward: 1879.78
  survival_pct: 95.46
  global_health: 56.31
- step: 119808
  fire_reward: 1795.8
  survival_pct: 94.89
  global_health: 56.05
- step: 120832
  fire_reward: 1884.27
  survival_pct: 95.53
  global_health: 56.89
- step: 121856
  fire_reward: 1914.36
  survival_pct: 95.42
  global_health: 56.8
- step: 122880
  fire_reward: 2182.07
  survival_pct: 96.58
  global_health: 56.33
- step: 123904
  fire_reward: 2017.24
  survival_pct: 95.83
  global_health: 56.71
- step: 124928
  fire_reward: 1953.42
  survival_pct: 95.28
  global_health: 55.19
- step: 125952
  fire_reward: 1725.96
  survival_pct: 93.98
  global_health: 54.73
- step: 126976
  fire_reward: 1820.61
  survival_pct: 94.67
  global_health: 55.33
- step: 128000
  fire_reward: 1946.85
  survival_pct: 95.2
  global_health: 56.1
- step: 129024
  fire_reward: 2049.78
  survival_pct: 95.63
  global_health: 56.43
- step: 130048
  fire_reward: 2086.66
  survival_pct: 96.15
  global_health: 55.85
- step: 131072
  fire_reward: 1937.37
  survival_pct: 95.4
  global_health: 56.6
- step: 132096
  fire_reward: 2079.38
  survival_pct: 95.74
  global_health: 55.55
- step: 133120
  fire_reward: 1674.79
  survival_pct: 93.89
  global_health: 55.87
- step: 134144
  fire_reward: 1899.84
  survival_pct: 95.71
  global_health: 57.23
- step: 135168
  fire_reward: 1928.07
  survival_pct: 95.0
  global_health: 56.48
- step: 136192
  fire_reward: 1829.25
  survival_pct: 94.61
  global_health: 56.0
- step: 137216
  fire_reward: 1824.9
  survival_pct: 94.89
  global_health: 55.17
- step: 138240
  fire_reward: 1954.93
  survival_pct: 95.25
  global_health: 56.13
- step: 139264
  fire_reward: 2129.54
  survival_pct: 96.37
  global_health: 56.29
- step: 140288
  fire_reward: 1737.54
  survival_pct: 94.02
  global_health: 55.51
- step: 141312
  fire_reward: 1794.33
  survival_pct: 93.89
  global_health: 54.83
- step: 142336
  fire_reward: 2008.55
  survival_pct: 94.91
  global_health: 54.42
- step: 143360
  fire_reward: 2175.57
  survival_pct: 96.57
  global_health: 55.9
- step: 144384
  fire_reward: 1698.15
  survival_pct: 92.96
  global_health: 54.53
- step: 145408
  fire_reward: 1714.47
  survival_pct: 94.0
  global_health: 55.03
- step: 146432
  fire_reward: 1920.48
  survival_pct: 95.26
  global_health: 56.84
- step: 147456
  fire_reward: 1766.69
  survival_pct: 94.11
  global_health: 55.83
- step: 148480
  fire_reward: 1888.45
  survival_pct: 94.26
  global_health: 55.14
- step: 149504
  fire_reward: 1833.58
  survival_pct: 94.79
  global_health: 56.19
- step: 150528
  fire_reward: 2000.88
  survival_pct: 95.49
  global_health: 55.63
- step: 151552
  fire_reward: 1896.75
  survival_pct: 94.92
  global_health: 55.48
- step: 152576
  fire_reward: 2103.96
  survival_pct: 96.76
  global_health: 57.41
- step: 153600
  fire_reward: 1962.44
  survival_pct: 94.81
  global_health: 55.46
- step: 154624
  fire_reward: 1798.11
  survival_pct: 93.89
  global_health: 55.23
- step: 155648
  fire_reward: 2273.51
  survival_pct: 96.54
  global_health: 55.35
- step: 156672
  fire_reward: 1964.24
  survival_pct: 95.5
  global_health: 56.19
- step: 157696
  fire_reward: 2002.7
  survival_pct: 96.18
  global_health: 57.18
- step: 158720
  fire_reward: 1996.79
  survival_pct: 95.9
  global_health: 56.05
- step: 159744
  fire_reward: 1921.2
  survival_pct: 96.09
  global_health: 57.23
- step: 160768
  fire_reward: 2081.79
  survival_pct: 95.83
  global_health: 56.86
- step: 161792
  fire_reward: 2017.68
  survival_pct: 95.74
  global_health: 56.28
- step: 162816
  fire_reward: 1874.07
  survival_pct: 94.44
  global_health: 54.9
- step: 163840
  fire_reward: 2011.3
  survival_pct: 95.79
  global_health: 56.53
- step: 164864
  fire_reward: 2030.08
  survival_pct: 95.83
  global_health: 55.32
- step: 165888
  fire_reward: 1903.52
  survival_pct: 95.28
  global_health: 56.31
- step: 166912
  fire_reward: 1972.56
  survival_pct: 95.63
  global_health: 55.65
- step: 167936
  fire_reward: 1799.06
  survival_pct: 95.26
  global_health: 56.42
- step: 168960
  fire_reward: 1776.17
  survival_pct: 94.44
  global_health: 56.1
- step: 169984
  fire_reward: 1848.06
  survival_pct: 95.21
  global_health: 55.58
- step: 171008
  fire_reward: 2026.74
  survival_pct: 95.98
  global_health: 56.55
- step: 172032
  fire_reward: 2016.14
  survival_pct: 95.56
  global_health: 56.96
- step: 173056
  fire_reward: 2125.31
  survival_pct: 95.97
  global_health: 55.74
- step: 174080
  fire_reward: 1933.76
  survival_pct: 95.56
  global_health: 56.77
- step: 175104
  fire_reward: 1839.32
  survival_pct: 95.0
  global_health: 57.16
- step: 176128
  fire_reward: 1972.23
  survival_pct: 95.53
  global_health: 56.32
- step: 177152
  fire_reward: 2023.72
  survival_pct: 96.04
  global_health: 56.28
- step: 178176
  fire_reward: 2047.18
  survival_pct: 95.53
  global_health: 55.38
- step: 179200
  fire_reward: 1698.67
  survival_pct: 94.26
  global_health: 54.51
- step: 180224
  fire_reward: 1843.46
  survival_pct: 94.11
  global_health: 54.9
- step: 181248
  fire_reward: 2194.64
  survival_pct: 96.35
  global_health: 56.73
- step: 182272
  fire_reward: 1973.16
  survival_pct: 95.09
  global_health: 56.12
- step: 183296
  fire_reward: 1847.28
  survival_pct: 94.22
  global_health: 53.9
- step: 184320
  fire_reward: 2033.82
  survival_pct: 95.52
  global_health: 55.74
- step: 185344
  fire_reward: 1819.31
  survival_pct: 95.0
  global_health: 56.22
- step: 186368
  fire_reward: 2069.62
  survival_pct: 96.08
  global_health: 56.9
- step: 187392
  fire_reward: 1981.19
  survival_pct: 95.31
  global_health: 55.89
- step: 188416
  fire_reward: 1964.85
  survival_pct: 95.93
  global_health: 56.85
- step: 189440
  fire_reward: 2020.29
  survival_pct: 95.35
  global_health: 55.27
- step: 190464
  fire_reward: 1899.12
  survival_pct: 95.48
  global_health: 57.04
- step: 191488
  fire_reward: 1915.06
  survival_pct: 94.54
  global_health: 53.86
- step: 192512
  fire_reward: 1929.77
  survival_pct: 95.35
  global_health: 56.58
- step: 193536
  fire_reward: 2220.8
  survival_pct: 95.79
  global_health: 55.12
- step: 194560
  fire_reward: 2037.6
  survival_pct: 96.36
  global_health: 56.83
- step: 195584
  fire_reward: 2077.82
  survival_pct: 96.59
  global_health: 56.53
- step: 196608
  fire_reward: 1679.45
  survival_pct: 93.12
  global_health: 54.8
- step: 197632
  fire_reward: 2121.16
  survival_pct: 96.55
  global_health: 56.4
- step: 198656
  fire_reward: 1933.67
  survival_pct: 95.0
  global_health: 56.24
- step: 199680
  fire_reward: 1801.47
  survival_pct: 93.95
  global_health: 55.72
- step: 200704
  fire_reward: 1877.07
  survival_pct: 95.0
  global_health: 55.43
- step: 201728
  fire_reward: 2061.72
  survival_pct: 96.15
  global_health: 56.95
- step: 202752
  fire_reward: 1942.61
  survival_pct: 95.39
  global_health: 56.3
- step: 203776
  fire_reward: 2051.16
  survival_pct: 95.45
  global_health: 55.15
- step: 204800
  fire_reward: 1728.77
  survival_pct: 93.54
  global_health: 55.33
- step: 205824
  fire_reward: 2152.85
  survival_pct: 96.75
  global_health: 56.43
- step: 206848
  fire_reward: 1885.75
  survival_pct: 94.35
  global_health: 55.1
- step: 207872
  fire_reward: 1729.9
  survival_pct: 94.31
  global_health: 55.24
- step: 208896
  fire_reward: 2040.68
  survival_pct: 96.04
  global_health: 57.4
- step: 209920
  fire_reward: 2214.26
  survival_pct: 96.2
  global_health: 56.09
- step: 210944
  fire_reward: 2037.11
  survival_pct: 95.52
  global_health: 55.38
- step: 211968
  fire_reward: 1928.36
  survival_pct: 95.42
  global_health: 56.17
- step: 212992
  fire_reward: 1981.26
  survival_pct: 95.17
  global_health: 55.67
- step: 214016
  fire_reward: 1878.31
  survival_pct: 94.75
  global_health: 56.16
- step: 215040
  fire_reward: 2005.99
  survival_pct: 95.94
  global_health: 56.72
- step: 216064
  fire_reward: 1795.27
  survival_pct: 94.1
  global_health: 55.49
- step: 217088
  fire_reward: 1895.42
  survival_pct: 94.61
  global_health: 55.24
- step: 218112
  fire_reward: 1942.25
  survival_pct: 95.09
  global_health: 56.2
- step: 219136
  fire_reward: 2058.75
  survival_pct: 96.54
  global_health: 57.23
- step: 220160
  fire_reward: 2033.37
  survival_pct: 96.08
  global_health: 56.94
- step: 221184
  fire_reward: 2160.67
  survival_pct: 95.5
  global_health: 55.07
- step: 222208
  fire_reward: 2135.53
  survival_pct: 96.37
  global_health: 56.64
- step: 223232
  fire_reward: 1813.63
  survival_pct: 94.27
  global_health: 54.5
- step: 224256
  fire_reward: 2007.88
  survival_pct: 95.58
  global_health: 55.97
- step: 225280
  fire_reward: 1791.15
  survival_pct: 94.81
  global_health: 55.8
- step: 226304
  fire_reward: 2136.53
  survival_pct: 96.21
  global_health: 56.07
- step: 227328
  fire_reward: 1983.73
  survival_pct: 95.17
  global_health: 55.66
- step: 228352
  fire_reward: 1866.51
  survival_pct: 95.29
  global_health: 56.7
- step: 229376
  fire_reward: 2177.89
  survival_pct: 96.4
  global_health: 57.37
- step: 230400
  fire_reward: 1991.01
  survival_pct: 95.83
  global_health: 56.22
- step: 231424
  fire_reward: 2105.61
  survival_pct: 95.96
  global_health: 56.32
- step: 232448
  fire_reward: 1976.15
  survival_pct: 95.1
  global_health: 54.5
- step: 233472
  fire_reward: 2055.78
  survival_pct: 95.63
  global_health: 55.79
- step: 234496
  fire_reward: 2039.85
  survival_pct: 96.39
  global_health: 56.56
- step: 235520
  fire_reward: 2034.87
  survival_pct: 95.42
  global_health: 56.15
- step: 236544
  fire_reward: 1787.82
  survival_pct: 94.9
  global_health: 55.85
- step: 237568
  fire_reward: 1812.59
  survival_pct: 94.23
  global_health: 55.03
- step: 238592
  fire_reward: 1757.74
  survival_pct: 94.51
  global_health: 54.97
- step: 239616
  fire_reward: 2212.05
  survival_pct: 97.04
  global_health: 56.54
- step: 240640
  fire_reward: 2109.24
  survival_pct: 95.94
  global_health: 55.93
- step: 241664
  fire_reward: 2072.6
  survival_pct: 95.42
  global_health: 55.39
- step: 242688
  fire_reward: 2035.18
  survival_pct: 95.31
  global_health: 55.33
- step: 243712
  fire_reward: 1929.48
  survival_pct: 95.0
  global_health: 55.59
- step: 244736
  fire_reward: 2015.97
  survival_pct: 95.42
  global_health: 55.26
- step: 245760
  fire_reward: 2007.4
  survival_pct: 95.83
  global_health: 56.69
- step: 246784
  fire_reward: 1920.14
  survival_pct: 95.39
  global_health: 56.22
- step: 247808
  fire_reward: 1998.3
  survival_pct: 95.7
  global_health: 55.64
- step: 248832
  fire_reward: 2046.73
  survival_pct: 95.56
  global_health: 54.5
- step: 249856
  fire_reward: 2232.52
  survival_pct: 96.76
  global_health: 56.71
- step: 250880
  fire_reward: 2064.29
  survival_pct: 96.37
  global_health: 57.03
- step: 251904
  fire_reward: 2081.84
  survival_pct: 95.73
  global_health: 56.9
- step: 252928
  fire_reward: 1975.66
  survival_pct: 96.04
  global_health: 57.68
- step: 253952
  fire_reward: 2078.77
  survival_pct: 96.32
  global_health: 56.56
- step: 254976
  fire_reward: 2047.18
  survival_pct: 95.65
  global_health: 56.24
- step: 256000
  fire_reward: 2162.35
  survival_pct: 96.67
  global_health: 57.01
- step: 257024
  fire_reward: 2034.88
  survival_pct: 95.59
  global_health: 55.93
- step: 258048
  fire_reward: 1971.7
  survival_pct: 95.1
  global_health: 55.38
- step: 259072
  fire_reward: 1975.63
  survival_pct: 95.78
  global_health: 56.57
- step: 260096
  fire_reward: 1949.73
  survival_pct: 95.21
  global_health: 56.33
- step: 261120
  fire_reward: 1933.63
  survival_pct: 95.46
  global_health: 55.91
- step: 262144
  fire_reward: 1874.91
  survival_pct: 95.1
  global_health: 57.15
- step: 263168
  fire_reward: 2119.46
  survival_pct: 95.89
  global_health: 56.11
- step: 264192
  fire_reward: 2082.91
  survival_pct: 95.78
  global_health: 56.1
- step: 265216
  fire_reward: 2235.84
  survival_pct: 96.08
  global_health: 55.21
- step: 266240
  fire_reward: 2235.61
  survival_pct: 97.42
  global_health: 56.18
- step: 267264
  fire_reward: 2047.54
  survival_pct: 95.98
  global_health: 56.07
- step: 268288
  fire_reward: 2056.86
  survival_pct: 95.68
  global_health: 55.89
- step: 269312
  fire_reward: 2290.46
  survival_pct: 97.4
  global_health: 57.73
- step: 270336
  fire_reward: 2152.7
  survival_pct: 96.25
  global_health: 55.83
- step: 271360
  fire_reward: 1845.86
  survival_pct: 94.51
  global_health: 55.72
- step: 272384
  fire_reward: 1948.4
  survival_pct: 95.52
  global_health: 56.4
- step: 273408
  fire_reward: 2117.1
  survival_pct: 96.57
  global_health: 57.81
- step: 274432
  fire_reward: 2143.32
  survival_pct: 96.15
  global_health: 57.11
- step: 275456
  fire_reward: 1793.02
  survival_pct: 94.51
  global_health: 55.76
- step: 276480
  fire_reward: 2101.23
  survival_pct: 96.39
  global_health: 56.85
- step: 277504
  fire_reward: 2045.01
  survival_pct: 95.1
  global_health: 55.04
- step: 278528
  fire_reward: 2061.08
  survival_pct: 96.48
  global_health: 57.13
- step: 279552
  fire_reward: 1903.2
  survival_pct: 95.08
  global_health: 56.93
- step: 280576
  fire_reward: 1987.77
  survival_pct: 95.69
  global_health: 56.32
- step: 281600
  fire_reward: 2254.81
  survival_pct: 96.96
  global_health: 57.55
- step: 282624
  fire_reward: 2096.52
  survival_pct: 95.83
  global_health: 55.86
- step: 283648
  fire_reward: 1903.27
  survival_pct: 94.44
  global_health: 55.09
- step: 284672
  fire_reward: 1878.66
  survival_pct: 94.69
  global_health: 55.98
- step: 285696
  fire_reward: 2134.32
  survival_pct: 95.94
  global_health: 56.03
- step: 286720
  fire_reward: 2059.56
  survival_pct: 95.61
  global_health: 55.38
- step: 287744
  fire_reward: 1936.77
  survival_pct: 96.04
  global_health: 56.15
- step: 288768
  fire_reward: 1923.76
  survival_pct: 94.8
  global_health: 55.89
- step: 289792
  fire_reward: 2155.21
  survival_pct: 96.04
  global_health: 56.1
- step: 290816
  fire_reward: 2170.75
  survival_pct: 96.37
  global_health: 57.02
- step: 291840
  fire_reward: 1994.94
  survival_pct: 96.22
  global_health: 56.79
- step: 292864
  fire_reward: 1970.16
  survival_pct: 95.2
  global_health: 55.37
- step: 293888
  fire_reward: 2021.6
  survival_pct: 95.69
  global_health: 56.81
- step: 294912
  fire_reward: 1985.33
  survival_pct: 95.49
  global_health: 56.37
- step: 295936
  fire_reward: 1922.92
  survival_pct: 95.75
  global_health: 57.18
- step: 296960
  fire_reward: 1946.55
  survival_pct: 95.88
  global_health: 56.34
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 237568
  window_end_step: 296960
  summaries: 59
  change: -1.021
  change_ci95:
  - -106.739
  - 104.698
  rise: 1119.708
commit: df8da9f142eefb17e7b685d0672ed817c2e332c7
evaluated_at_commit: 9662121fe1c8c966dc6cc369e0a44bd0c411b3a8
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
  - arlr-o-clone
  fires:
  - fire-agent:vs-arlr-o-clone
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-arlr-o-clone
    n: 20
    survival_pct: 90.5
    survival_pct_sem: 1.715
    global_health: 51.64
    global_health_sem: 0.875
    fire_deaths: 1.8
    smoke_deaths: 3.9
    difficulty: 1935.421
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
    fire: fire-agent:vs-arlr-o-clone
    n: 20
    survival_pct: 94.333
    survival_pct_sem: 0.841
    global_health: 56.066
    global_health_sem: 0.829
    fire_deaths: 0.75
    smoke_deaths: 2.65
    difficulty: 1857.869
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
    fire: fire-agent:vs-arlr-o-clone
    n: 20
    survival_pct: 93.333
    survival_pct_sem: 1.363
    global_health: 55.98
    global_health_sem: 0.969
    fire_deaths: 1.35
    smoke_deaths: 2.65
    difficulty: 2027.68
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
  - strategy: arlr-o-clone
    fire: fire-agent:vs-arlr-o-clone
    n: 20
    survival_pct: 95.917
    survival_pct_sem: 0.75
    global_health: 57.049
    global_health_sem: 0.759
    fire_deaths: 0.65
    smoke_deaths: 1.8
    difficulty: 1930.385
  - strategy: arlr-o-clone
    fire: random
    n: 20
    survival_pct: 81.667
    survival_pct_sem: 4.273
    global_health: 49.578
    global_health_sem: 2.373
    fire_deaths: 6.05
    smoke_deaths: 4.95
    difficulty: 4371.081
shipped_at: '2026-12-24T14:22:43+00:00'
