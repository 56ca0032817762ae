format: firescape-policy-card v1
name: rlr-b-clone
description: 'RLR-B clone: robots cloned from the planner''s demonstrations (MA-POCA
  with a cloning loss, door deadlines in the observation) against random fire, basic
  reward'
policy:
  file: policy.pt
  sha256: 398857cb91d6f8eb57255e9a5bc432ccfcc225f75c28be7fd8811e6341d48b5b
  step: 150528
  source: rlr-b-demos600/policy.pt
training:
  run_id: rlr-b-demos600
  seed: 0
  env_steps: 150528
  updates: 74
  fire_updates: 0
  wall_time_s: 2424.195448828
  wall_time_from: checkpoint
  sessions: 1
  config:
    env:
      building: null
      fire: random
      level: L3
      reward: basic
      robot_command: learned
      training: true
      population: null
      max_decision_interval_s: 10.0
      grid_size: 40
      max_cycles: null
      navigation_credit: once_toward_exit
      route_features: door_deadlines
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
        demo_path: results/demos/greedy_routes_600.npz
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
    max_steps: 150000
    checkpoint_interval: 50000
    keep_checkpoints: 5
    summary_freq: 5000
    seed: 0
    torch_threads: 1
    update_threads: 1
commit: 3f5f48f894af803ca9eab4c6e361b2f35950b266
evaluated_at_commit: 2a3995bd95797834431593a56fcbaeaf3eca7f7f
machine:
  cpu_cores: 2
  platform: Linux-6.18.44-fc-v2836-x86_64-with-glibc2.36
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
  - strategy: rlr-b-clone
    level: L1
    n: 20
    survival_pct: 95.0
    survival_pct_sem: 0.617
    global_health: 56.361
    global_health_sem: 0.638
  - strategy: rlr-b-clone
    level: L2
    n: 20
    survival_pct: 94.667
    survival_pct_sem: 0.852
    global_health: 56.512
    global_health_sem: 0.649
  - strategy: rlr-b-clone
    level: L3
    n: 20
    survival_pct: 63.917
    survival_pct_sem: 0.999
    global_health: 38.346
    global_health_sem: 0.759
  - strategy: rlr-b-clone
    level: L4
    n: 20
    survival_pct: 64.167
    survival_pct_sem: 1.277
    global_health: 42.535
    global_health_sem: 0.814
  - strategy: rlr-b-clone
    level: L5
    n: 20
    survival_pct: 53.5
    survival_pct_sem: 1.692
    global_health: 35.767
    global_health_sem: 1.196
shipped_at: '2026-12-17T12:35:26+00:00'
earlier_evaluations:
- evaluated_at_commit: 3f5f48f894af803ca9eab4c6e361b2f35950b266
  replaced_at: '2026-12-24T08:48:31+00:00'
  evaluation:
    episodes: 10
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
      n: 10
      survival_pct: 92.333
      survival_pct_sem: 1.272
      global_health: 52.739
      global_health_sem: 1.023
    - strategy: none
      level: L2
      n: 10
      survival_pct: 90.5
      survival_pct_sem: 0.862
      global_health: 51.903
      global_health_sem: 0.842
    - strategy: none
      level: L3
      n: 10
      survival_pct: 66.833
      survival_pct_sem: 2.1
      global_health: 38.192
      global_health_sem: 0.903
    - strategy: none
      level: L4
      n: 10
      survival_pct: 54.833
      survival_pct_sem: 1.371
      global_health: 37.115
      global_health_sem: 1.036
    - strategy: none
      level: L5
      n: 10
      survival_pct: 46.833
      survival_pct_sem: 3.877
      global_health: 31.31
      global_health_sem: 2.277
    - strategy: planner
      level: L1
      n: 10
      survival_pct: 97.333
      survival_pct_sem: 0.667
      global_health: 58.158
      global_health_sem: 0.67
    - strategy: planner
      level: L2
      n: 10
      survival_pct: 96.167
      survival_pct_sem: 0.931
      global_health: 56.49
      global_health_sem: 0.961
    - strategy: planner
      level: L3
      n: 10
      survival_pct: 73.167
      survival_pct_sem: 1.747
      global_health: 40.055
      global_health_sem: 0.865
    - strategy: planner
      level: L4
      n: 10
      survival_pct: 62.5
      survival_pct_sem: 1.389
      global_health: 42.209
      global_health_sem: 0.849
    - strategy: planner
      level: L5
      n: 10
      survival_pct: 55.333
      survival_pct_sem: 2.776
      global_health: 35.918
      global_health_sem: 1.842
    - strategy: rlr-b-clone
      level: L1
      n: 10
      survival_pct: 96.5
      survival_pct_sem: 0.678
      global_health: 56.392
      global_health_sem: 0.972
    - strategy: rlr-b-clone
      level: L2
      n: 10
      survival_pct: 95.333
      survival_pct_sem: 0.737
      global_health: 55.67
      global_health_sem: 0.943
    - strategy: rlr-b-clone
      level: L3
      n: 10
      survival_pct: 62.833
      survival_pct_sem: 2.109
      global_health: 37.149
      global_health_sem: 0.905
    - strategy: rlr-b-clone
      level: L4
      n: 10
      survival_pct: 63.667
      survival_pct_sem: 2.015
      global_health: 42.333
      global_health_sem: 1.156
    - strategy: rlr-b-clone
      level: L5
      n: 10
      survival_pct: 55.333
      survival_pct_sem: 3.121
      global_health: 35.963
      global_health_sem: 1.737
