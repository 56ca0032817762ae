# Experiment 1 (paper §V-B-2 a, Fig. 5): does the evacuation efficiency E (eq. 12) track the outcomes?
# Every strategy on every level with the spread drawn from each episode's seed (the paper: "one
# thousand test iterations under five predefined difficulty conditions", difficulty indicators that
# vary), all scored with ONE calibration of E fitted on the selection seeds; survival rate and global
# health by difficulty band (the paper's HA axis on h, and on the fixed-horizon h_120) and E
# threshold, and by band of E. Flags of `firescape experiment exp1` override these values.
#   firescape experiment exp1 --config configs/experiments/exp1.yaml --out results/exp1
experiment: exp1
strategies: [none, greedy, planner, rlr, arlr, rlr-o-clone, arlr-o-clone]  # rlr, arlr: from scratch; *-clone: the planner's clones
levels: [L1:drawn, L2:drawn, L3:drawn, L4:drawn, L5:drawn]
episodes: 200            # per strategy and level: 1,000 per strategy
seed: 0                  # seeds seed .. seed + episodes - 1 (the table seeds 0-199)
workers: 1
building: null           # null = the shipped default building
population: null
constants: null          # a constants file; null: calibrate here first (saved as out/constants.yaml)
# the one calibration, on the selection seeds (never the table seeds: checked)
calibration_strategies: [none, greedy, planner, rlr, arlr, rlr-o-clone, arlr-o-clone]  # their episodes, pooled, fix k and beta
calibration_episodes: 8  # seeds per calibration strategy and level (from calibration_seed)
calibration_seed: 1000000
worst_case_strategy: none  # the robots of the GWC search for R_w (key point 1: no influence)
worst_seeds: 5           # GWC seeds, from calibration_seed
best_seeds: 5            # spawns of R_b (eq. 14), from calibration_seed
candidates: 6            # GWC candidate cells per fire slot
# the paper's difficulty axes HA2.5K .. HA4.5K, each +- 250 (ours); below and above: two open bands
difficulty_edges: [2250, 2750, 3250, 3750, 4250, 4750]
thresholds: [1.0, 1.1, 1.2, 1.3, 1.4]  # E >= t (Fig. 5's panels) and the edges of the E bands
reward: optimized        # weights of R: optimized (ARLR-O) or basic
