format: firescape-fire-agent-card v1
name: vs-greedy
note: 'PPO on eq. 10 against the paper''s greedy robots on the world after 0.2.0 (stairs,
  pinned level sources): 40,000 fire decisions (trained at 0133af0; its reward rose
  to about 1,700 in the first 8,000 and drifted up a little after, not flat by the
  card''s plateau test at 40,000), then resumed at a7c9bbb to 50,000 (--resume --max-steps,
  which raised its learning rate again on the longer schedule). Flat by the plateau
  test at 50,000; the verdict flickers near its bound (flat at 6 of the 10 summaries
  after 40,000). Its fires are easier than random fire for every strategy: eq. 10
  pays the fire for hurt evacuees and charges it for deaths.'
trained_against: greedy
fire_agent:
  file: fire_agent.pt
  sha256: 388830b36a3396f30d4829122763dc0278d4f5012902777ab46ec66d9c2b6e59
  step: 50000
  decisions: 50000
  source: fa-greedy-s0-long/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-greedy-s0-long
  seed: 0
  env_steps: 50000
  decisions: 50000
  updates: 99
  wall_time_s: 2719.7
  config:
    against: greedy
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
    max_steps: 50000
    stop: max_steps
    checkpoint_interval: 4096
    keep_checkpoints: 3
    summary_freq: 1024
    seed: 0
    torch_threads: 1
reward_curve:
- step: 1024
  fire_reward: -145.37
  survival_pct: 82.5
  global_health: 50.41
- step: 2048
  fire_reward: 203.97
  survival_pct: 84.48
  global_health: 51.71
- step: 3072
  fire_reward: 247.59
  survival_pct: 84.86
  global_health: 51.66
- step: 4096
  fire_reward: 1174.45
  survival_pct: 90.74
  global_health: 54.35
- step: 5120
  fire_reward: 1014.87
  survival_pct: 89.69
  global_health: 53.88
- step: 6144
  fire_reward: 1441.19
  survival_pct: 92.36
  global_health: 54.72
- step: 7168
  fire_reward: 1435.39
  survival_pct: 92.36
  global_health: 55.35
- step: 8192
  fire_reward: 1691.58
  survival_pct: 93.76
  global_health: 55.2
- step: 9216
  fire_reward: 1599.06
  survival_pct: 93.24
  global_health: 55.18
- step: 10240
  fire_reward: 1699.03
  survival_pct: 94.04
  global_health: 55.77
- step: 11264
  fire_reward: 1649.73
  survival_pct: 93.68
  global_health: 55.33
- step: 12288
  fire_reward: 1669.66
  survival_pct: 93.83
  global_health: 55.75
- step: 13312
  fire_reward: 1779.85
  survival_pct: 94.49
  global_health: 55.94
- step: 14336
  fire_reward: 1637.66
  survival_pct: 93.65
  global_health: 55.35
- step: 15360
  fire_reward: 1693.34
  survival_pct: 93.88
  global_health: 55.35
- step: 16384
  fire_reward: 1695.09
  survival_pct: 93.97
  global_health: 55.5
- step: 17408
  fire_reward: 1826.01
  survival_pct: 94.4
  global_health: 55.57
- step: 18432
  fire_reward: 1706.3
  survival_pct: 94.09
  global_health: 55.31
- step: 19456
  fire_reward: 1753.35
  survival_pct: 94.51
  global_health: 56.04
- step: 20480
  fire_reward: 1622.12
  survival_pct: 93.23
  global_health: 54.49
- step: 21504
  fire_reward: 1697.57
  survival_pct: 94.05
  global_health: 55.54
- step: 22528
  fire_reward: 1743.79
  survival_pct: 94.22
  global_health: 55.49
- step: 23552
  fire_reward: 1760.99
  survival_pct: 94.39
  global_health: 55.77
- step: 24576
  fire_reward: 1711.21
  survival_pct: 93.92
  global_health: 55.29
- step: 25600
  fire_reward: 1734.73
  survival_pct: 93.95
  global_health: 55.41
- step: 26624
  fire_reward: 1762.84
  survival_pct: 94.32
  global_health: 55.72
- step: 27648
  fire_reward: 1681.56
  survival_pct: 93.96
  global_health: 55.68
- step: 28672
  fire_reward: 1684.45
  survival_pct: 93.93
  global_health: 55.48
- step: 29696
  fire_reward: 1638.71
  survival_pct: 93.65
  global_health: 55.4
- step: 30720
  fire_reward: 1772.0
  survival_pct: 94.24
  global_health: 55.33
- step: 31744
  fire_reward: 1672.24
  survival_pct: 93.95
  global_health: 55.29
- step: 32768
  fire_reward: 1697.73
  survival_pct: 93.98
  global_health: 55.12
- step: 33792
  fire_reward: 1709.41
  survival_pct: 93.91
  global_health: 55.6
- step: 34816
  fire_reward: 1736.0
  survival_pct: 94.08
  global_health: 55.92
- step: 35840
  fire_reward: 1738.28
  survival_pct: 94.31
  global_health: 55.59
- step: 36864
  fire_reward: 1759.66
  survival_pct: 94.3
  global_health: 55.55
- step: 37888
  fire_reward: 1829.06
  survival_pct: 94.82
  global_health: 56.18
- step: 38912
  fire_reward: 1824.01
  survival_pct: 94.45
  global_health: 55.26
- step: 39936
  fire_reward: 1785.96
  survival_pct: 94.38
  global_health: 55.48
- step: 40000
  fire_reward: 1754.3
  survival_pct: 93.96
  global_health: 54.41
- step: 40960
  fire_reward: 1777.22
  survival_pct: 94.54
  global_health: 56.1
- step: 41984
  fire_reward: 1766.6
  survival_pct: 94.35
  global_health: 56.2
- step: 43008
  fire_reward: 1662.33
  survival_pct: 94.08
  global_health: 55.83
- step: 44032
  fire_reward: 1701.41
  survival_pct: 94.1
  global_health: 55.78
- step: 45056
  fire_reward: 1806.4
  survival_pct: 94.71
  global_health: 56.26
- step: 46080
  fire_reward: 1694.34
  survival_pct: 93.8
  global_health: 55.57
- step: 47104
  fire_reward: 1729.95
  survival_pct: 94.14
  global_health: 55.55
- step: 48128
  fire_reward: 1779.58
  survival_pct: 94.51
  global_health: 55.63
- step: 49152
  fire_reward: 1709.01
  survival_pct: 94.01
  global_health: 55.37
- step: 50000
  fire_reward: 1748.15
  survival_pct: 94.18
  global_health: 55.86
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 40000
  window_end_step: 50000
  summaries: 11
  change: -12.432
  change_ci95:
  - -109.786
  - 84.922
  rise: 1884.396
commit: a7c9bbb4e8c9c23ef955c05f9a30ec8ffaa50ade
evaluated_at_commit: a7c9bbb4e8c9c23ef955c05f9a30ec8ffaa50ade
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
  - fire-agent:vs-greedy
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-greedy
    n: 20
    survival_pct: 89.417
    survival_pct_sem: 1.264
    global_health: 51.583
    global_health_sem: 0.76
    fire_deaths: 1.4
    smoke_deaths: 4.95
    difficulty: 2036.755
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
    fire: fire-agent:vs-greedy
    n: 20
    survival_pct: 92.667
    survival_pct_sem: 1.235
    global_health: 55.368
    global_health_sem: 0.924
    fire_deaths: 1.15
    smoke_deaths: 3.25
    difficulty: 2025.724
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
    fire: fire-agent:vs-greedy
    n: 20
    survival_pct: 93.667
    survival_pct_sem: 0.957
    global_health: 56.599
    global_health_sem: 0.729
    fire_deaths: 0.85
    smoke_deaths: 2.95
    difficulty: 1869.714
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
shipped_at: '2026-12-24T12:12:39+00:00'
