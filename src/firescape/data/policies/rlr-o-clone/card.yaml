format: firescape-policy-card v1
name: rlr-o-clone
description: 'RLR-O clone: robots cloned from the planner''s demonstrations (MA-POCA
  with a cloning loss, the planner''s plan in the observation) against random fire,
  optimized reward'
policy:
  file: policy.pt
  sha256: 67aa474d54f2e44ff4f675fd2c045fe6bd7a8183bb719f2f2e907e9107e6b863
  step: 100352
  source: rlr-o-plan/policy.pt
training:
  run_id: rlr-o-plan
  seed: 0
  env_steps: 100352
  updates: 49
  fire_updates: 0
  wall_time_s: 2342.7401401009997
  wall_time_from: checkpoint
  sessions: 1
  config:
    env:
      building: null
      fire: random
      level: L3
      reward: optimized
      robot_command: learned
      training: true
      population: null
      max_decision_interval_s: 10.0
      grid_size: 40
      max_cycles: null
      navigation_credit: once_toward_exit
      route_features: greedy_plan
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
      behavioral_cloning:
        demo_path: results/demos/greedy_plan_600.npz
        strength: 0.5
        steps: 100000
        samples_per_update: 0
        batch_size: 512
        warm_start_epochs: 20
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
    workers: 1
    max_steps: 100000
    checkpoint_interval: 50000
    keep_checkpoints: 5
    summary_freq: 5000
    seed: 0
    torch_threads: 1
    update_threads: 1
commit: 76285e2750656d9d0edc2f4a8e8e216850578f50
evaluated_at_commit: 2a3995bd95797834431593a56fcbaeaf3eca7f7f
machine:
  cpu_cores: 2
  platform: Linux-6.18.44-fc-v4990-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  hosts:
  - vm
evaluation:
  episodes: 20
  seed: 1000000
  levels:
  - L1
  - L2
  - L3
  - L4
  - L5
  sampled: true
  rows:
  - strategy: none
    level: L1
    n: 20
    survival_pct: 94.5
    survival_pct_sem: 0.652
    global_health: 54.182
    global_health_sem: 0.762
  - strategy: none
    level: L2
    n: 20
    survival_pct: 91.0
    survival_pct_sem: 0.9
    global_health: 53.124
    global_health_sem: 0.766
  - strategy: none
    level: L3
    n: 20
    survival_pct: 69.917
    survival_pct_sem: 1.015
    global_health: 39.827
    global_health_sem: 0.729
  - strategy: none
    level: L4
    n: 20
    survival_pct: 53.75
    survival_pct_sem: 1.585
    global_health: 36.679
    global_health_sem: 0.957
  - strategy: none
    level: L5
    n: 20
    survival_pct: 42.167
    survival_pct_sem: 2.016
    global_health: 29.446
    global_health_sem: 1.416
  - strategy: greedy
    level: L1
    n: 20
    survival_pct: 95.333
    survival_pct_sem: 0.721
    global_health: 56.887
    global_health_sem: 0.839
  - strategy: greedy
    level: L2
    n: 20
    survival_pct: 93.917
    survival_pct_sem: 0.899
    global_health: 56.575
    global_health_sem: 0.668
  - strategy: greedy
    level: L3
    n: 20
    survival_pct: 64.667
    survival_pct_sem: 0.91
    global_health: 38.707
    global_health_sem: 0.622
  - strategy: greedy
    level: L4
    n: 20
    survival_pct: 63.167
    survival_pct_sem: 1.71
    global_health: 42.648
    global_health_sem: 1.04
  - strategy: greedy
    level: L5
    n: 20
    survival_pct: 54.0
    survival_pct_sem: 1.823
    global_health: 36.392
    global_health_sem: 1.376
  - strategy: planner
    level: L1
    n: 20
    survival_pct: 95.667
    survival_pct_sem: 0.656
    global_health: 57.603
    global_health_sem: 0.727
  - strategy: planner
    level: L2
    n: 20
    survival_pct: 95.917
    survival_pct_sem: 0.622
    global_health: 57.546
    global_health_sem: 0.583
  - strategy: planner
    level: L3
    n: 20
    survival_pct: 74.25
    survival_pct_sem: 1.316
    global_health: 41.85
    global_health_sem: 0.873
  - strategy: planner
    level: L4
    n: 20
    survival_pct: 64.417
    survival_pct_sem: 1.391
    global_health: 43.272
    global_health_sem: 0.867
  - strategy: planner
    level: L5
    n: 20
    survival_pct: 54.75
    survival_pct_sem: 1.835
    global_health: 36.96
    global_health_sem: 1.412
  - strategy: rlr-o-clone
    level: L1
    n: 20
    survival_pct: 96.917
    survival_pct_sem: 0.544
    global_health: 57.124
    global_health_sem: 0.751
  - strategy: rlr-o-clone
    level: L2
    n: 20
    survival_pct: 94.583
    survival_pct_sem: 0.754
    global_health: 56.558
    global_health_sem: 0.716
  - strategy: rlr-o-clone
    level: L3
    n: 20
    survival_pct: 73.333
    survival_pct_sem: 1.285
    global_health: 40.459
    global_health_sem: 0.796
  - strategy: rlr-o-clone
    level: L4
    n: 20
    survival_pct: 63.333
    survival_pct_sem: 1.004
    global_health: 41.905
    global_health_sem: 0.741
  - strategy: rlr-o-clone
    level: L5
    n: 20
    survival_pct: 53.333
    survival_pct_sem: 2.173
    global_health: 35.841
    global_health_sem: 1.641
shipped_at: '2026-12-22T06:59:27+00:00'
earlier_evaluations:
- evaluated_at_commit: 76285e2750656d9d0edc2f4a8e8e216850578f50
  replaced_at: '2026-12-24T08:41:35+00:00'
  evaluation:
    episodes: 20
    seed: 0
    levels:
    - L1
    - L2
    - L3
    - L4
    - L5
    sampled: true
    rows:
    - strategy: none
      level: L1
      n: 20
      survival_pct: 92.083
      survival_pct_sem: 0.887
      global_health: 52.623
      global_health_sem: 0.81
    - strategy: none
      level: L2
      n: 20
      survival_pct: 90.083
      survival_pct_sem: 0.779
      global_health: 51.269
      global_health_sem: 0.601
    - strategy: none
      level: L3
      n: 20
      survival_pct: 67.167
      survival_pct_sem: 1.128
      global_health: 37.86
      global_health_sem: 0.516
    - strategy: none
      level: L4
      n: 20
      survival_pct: 55.25
      survival_pct_sem: 1.083
      global_health: 36.855
      global_health_sem: 0.703
    - strategy: none
      level: L5
      n: 20
      survival_pct: 47.0
      survival_pct_sem: 2.384
      global_health: 31.31
      global_health_sem: 1.464
    - strategy: planner
      level: L1
      n: 20
      survival_pct: 96.667
      survival_pct_sem: 0.605
      global_health: 57.614
      global_health_sem: 0.604
    - strategy: planner
      level: L2
      n: 20
      survival_pct: 95.25
      survival_pct_sem: 0.891
      global_health: 55.783
      global_health_sem: 0.755
    - strategy: planner
      level: L3
      n: 20
      survival_pct: 71.833
      survival_pct_sem: 1.367
      global_health: 39.205
      global_health_sem: 0.619
    - strategy: planner
      level: L4
      n: 20
      survival_pct: 64.167
      survival_pct_sem: 1.365
      global_health: 42.687
      global_health_sem: 0.829
    - strategy: planner
      level: L5
      n: 20
      survival_pct: 55.75
      survival_pct_sem: 1.985
      global_health: 36.453
      global_health_sem: 1.278
    - strategy: rlr-o-clone
      level: L1
      n: 20
      survival_pct: 96.0
      survival_pct_sem: 0.884
      global_health: 55.445
      global_health_sem: 0.811
    - strategy: rlr-o-clone
      level: L2
      n: 20
      survival_pct: 95.667
      survival_pct_sem: 0.688
      global_health: 55.324
      global_health_sem: 0.726
    - strategy: rlr-o-clone
      level: L3
      n: 20
      survival_pct: 71.333
      survival_pct_sem: 1.439
      global_health: 38.927
      global_health_sem: 0.648
    - strategy: rlr-o-clone
      level: L4
      n: 20
      survival_pct: 65.167
      survival_pct_sem: 1.394
      global_health: 42.542
      global_health_sem: 0.793
    - strategy: rlr-o-clone
      level: L5
      n: 20
      survival_pct: 57.917
      survival_pct_sem: 2.562
      global_health: 36.937
      global_health_sem: 1.611
