format: firescape-fire-agent-card v1
name: vs-planner
note: 'PPO on eq. 10 against the planner''s robots on the world after 0.2.0: 58,104
  fire decisions. Trained to 40,000 (run fa-planner-s0, main 0133af0), where the card''s
  plateau test saw a drift up (+86, 95 % -98 to +270, bound 180); resumed in a copy
  (run fa-planner-s0-long) with --until-flat --max-steps 80000, which raised the learning
  rate again on the longer schedule; the reward dipped by about 100 and came back.
  --until-flat stopped it at 50,176 on an interval that excluded zero (-75, -148 to
  -2); trained on, the test called the curve flat at each of the 7 summaries from
  51,200 to 57,344 (change -63 to +26, intervals at most +-71 against a bound of 177),
  and the run was stopped there with SIGTERM. The 40,000-decision agent is still playable
  as fire-agent:runs/fire/fa-planner-s0.'
trained_against: planner
fire_agent:
  file: fire_agent.pt
  sha256: 3576180eec11a9290fefcb9b195e68114dc984008c434b23db74c6a94be91999
  step: 58104
  decisions: 58112
  source: fa-planner-s0-long/fire_agent.pt
env:
  building: null
  population: null
  grid_size: 40
  fire_sources: 8
  first_fire_s: 0.0
  fire_interval_s: 10.0
  training: true
training:
  run_id: fa-planner-s0-long
  seed: 0
  env_steps: 58104
  decisions: 58112
  updates: 114
  wall_time_s: 5315.7
  config:
    against: planner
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
    max_steps: 80000
    stop: max_steps
    checkpoint_interval: 4096
    keep_checkpoints: 3
    summary_freq: 1024
    seed: 0
    torch_threads: 1
reward_curve:
- step: 1024
  fire_reward: 182.12
  survival_pct: 84.67
  global_health: 51.71
- step: 2048
  fire_reward: 406.86
  survival_pct: 85.81
  global_health: 52.28
- step: 3072
  fire_reward: 600.36
  survival_pct: 86.93
  global_health: 52.46
- step: 4096
  fire_reward: 1406.91
  survival_pct: 92.3
  global_health: 55.16
- step: 5120
  fire_reward: 1331.45
  survival_pct: 91.74
  global_health: 54.97
- step: 6144
  fire_reward: 1699.38
  survival_pct: 93.78
  global_health: 55.75
- step: 7168
  fire_reward: 1769.7
  survival_pct: 94.24
  global_health: 56.18
- step: 8192
  fire_reward: 1851.81
  survival_pct: 94.73
  global_health: 55.8
- step: 9216
  fire_reward: 1766.86
  survival_pct: 94.43
  global_health: 56.17
- step: 10240
  fire_reward: 1870.46
  survival_pct: 95.13
  global_health: 56.5
- step: 11264
  fire_reward: 1890.13
  survival_pct: 95.17
  global_health: 56.08
- step: 12288
  fire_reward: 1926.99
  survival_pct: 95.47
  global_health: 56.63
- step: 13312
  fire_reward: 1960.0
  survival_pct: 95.59
  global_health: 56.6
- step: 14336
  fire_reward: 1872.31
  survival_pct: 95.23
  global_health: 56.21
- step: 15360
  fire_reward: 1912.24
  survival_pct: 95.35
  global_health: 56.21
- step: 16384
  fire_reward: 1908.2
  survival_pct: 95.35
  global_health: 56.18
- step: 17408
  fire_reward: 2022.6
  survival_pct: 95.68
  global_health: 56.34
- step: 18432
  fire_reward: 1944.7
  survival_pct: 95.73
  global_health: 56.41
- step: 19456
  fire_reward: 1899.11
  survival_pct: 95.52
  global_health: 56.76
- step: 20480
  fire_reward: 1958.49
  survival_pct: 95.21
  global_health: 55.59
- step: 21504
  fire_reward: 1928.31
  survival_pct: 95.44
  global_health: 56.31
- step: 22528
  fire_reward: 1953.76
  survival_pct: 95.79
  global_health: 56.42
- step: 23552
  fire_reward: 1931.72
  survival_pct: 95.49
  global_health: 56.51
- step: 24576
  fire_reward: 1904.03
  survival_pct: 95.16
  global_health: 55.91
- step: 25600
  fire_reward: 1924.44
  survival_pct: 95.26
  global_health: 56.36
- step: 26624
  fire_reward: 1923.27
  survival_pct: 95.43
  global_health: 56.52
- step: 27648
  fire_reward: 1907.88
  survival_pct: 95.43
  global_health: 56.33
- step: 28672
  fire_reward: 1944.16
  survival_pct: 95.23
  global_health: 56.22
- step: 29696
  fire_reward: 1850.39
  survival_pct: 94.99
  global_health: 56.34
- step: 30720
  fire_reward: 1954.69
  survival_pct: 95.13
  global_health: 55.9
- step: 31744
  fire_reward: 1901.29
  survival_pct: 95.2
  global_health: 56.16
- step: 32768
  fire_reward: 1888.47
  survival_pct: 95.1
  global_health: 56.01
- step: 33792
  fire_reward: 1994.25
  survival_pct: 95.69
  global_health: 56.33
- step: 34816
  fire_reward: 1941.7
  survival_pct: 95.48
  global_health: 56.65
- step: 35840
  fire_reward: 1961.73
  survival_pct: 95.56
  global_health: 56.41
- step: 36864
  fire_reward: 2011.97
  survival_pct: 95.82
  global_health: 56.36
- step: 37888
  fire_reward: 2095.05
  survival_pct: 96.38
  global_health: 56.84
- step: 38912
  fire_reward: 2061.6
  survival_pct: 96.05
  global_health: 56.21
- step: 39936
  fire_reward: 1914.57
  survival_pct: 95.34
  global_health: 56.07
- step: 40000
  fire_reward: 1746.32
  survival_pct: 95.83
  global_health: 55.44
- step: 40960
  fire_reward: 2046.19
  survival_pct: 96.29
  global_health: 56.84
- step: 41984
  fire_reward: 1982.5
  survival_pct: 95.79
  global_health: 56.78
- step: 43008
  fire_reward: 1941.7
  survival_pct: 95.52
  global_health: 56.44
- step: 44032
  fire_reward: 1918.29
  survival_pct: 95.23
  global_health: 56.7
- step: 45056
  fire_reward: 1974.11
  survival_pct: 95.63
  global_health: 56.49
- step: 46080
  fire_reward: 1932.01
  survival_pct: 95.38
  global_health: 56.52
- step: 47104
  fire_reward: 1973.8
  survival_pct: 95.55
  global_health: 56.22
- step: 48128
  fire_reward: 1940.11
  survival_pct: 95.48
  global_health: 56.33
- step: 49152
  fire_reward: 1919.02
  survival_pct: 95.34
  global_health: 56.32
- step: 50176
  fire_reward: 1930.0
  survival_pct: 95.26
  global_health: 56.51
- step: 51200
  fire_reward: 1953.49
  survival_pct: 95.55
  global_health: 56.75
- step: 52224
  fire_reward: 1954.29
  survival_pct: 95.64
  global_health: 56.23
- step: 53248
  fire_reward: 1922.32
  survival_pct: 95.51
  global_health: 56.6
- step: 54272
  fire_reward: 1958.94
  survival_pct: 95.61
  global_health: 56.57
- step: 55296
  fire_reward: 2027.12
  survival_pct: 95.89
  global_health: 56.71
- step: 56320
  fire_reward: 1964.32
  survival_pct: 95.82
  global_health: 56.63
- step: 57344
  fire_reward: 1908.59
  survival_pct: 95.4
  global_health: 56.05
plateau:
  key: fire_reward
  fraction: 0.2
  tolerance: 0.1
  flat: true
  window_start_step: 45875
  window_end_step: 57344
  summaries: 12
  change: 17.057
  change_ci95:
  - -50.07
  - 84.184
  rise: 1766.547
commit: 362c2120c0c7db958f8f37fc8a4d0844543fe1e5
evaluated_at_commit: ccac113879bfd9b3fd69a5ed9802871a823a36fc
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
  - fire-agent:vs-planner
  - random
  sampled: true
  rows:
  - strategy: none
    fire: fire-agent:vs-planner
    n: 20
    survival_pct: 89.667
    survival_pct_sem: 1.73
    global_health: 51.741
    global_health_sem: 0.888
    fire_deaths: 0.95
    smoke_deaths: 5.25
    difficulty: 1776.694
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
    fire: fire-agent:vs-planner
    n: 20
    survival_pct: 92.5
    survival_pct_sem: 1.532
    global_health: 55.244
    global_health_sem: 1.023
    fire_deaths: 1.05
    smoke_deaths: 3.45
    difficulty: 1834.386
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
    fire: fire-agent:vs-planner
    n: 20
    survival_pct: 93.25
    survival_pct_sem: 1.493
    global_health: 56.28
    global_health_sem: 0.959
    fire_deaths: 0.85
    smoke_deaths: 3.2
    difficulty: 1815.746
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
shipped_at: '2026-12-24T15:50:33+00:00'
