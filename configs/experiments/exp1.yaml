# Experiment 1 (paper §V-B-2 a, Fig. 5): does the evacuation efficiency E (eq. 12) track the outcomes?
# Random-fire episodes of one strategy; E per episode from the constants; survival rate and global
# health per difficulty band and E threshold. Flags of `firescape experiment exp1` override these.
experiment: exp1
strategy: greedy
level: random            # random fire sources (the paper: random difficulty)
episodes: 1000
seed: 0                  # seeds seed .. seed + episodes - 1
workers: 2
building: null           # null = the shipped default building
population: null
constants: null          # a file from `firescape calibrate`; null: calibrate first (saved as out/constants.yaml)
calibration_episodes: 100  # episodes that fix k and beta when calibrating here
calibration_seed: 100000   # their first seed (apart from the experiment's)
candidates: 6            # GWC candidate cells per fire slot
bands: 5                 # difficulty bands by quantiles of h (ours; the paper's HA axes)
thresholds: [1.0, 1.1, 1.2, 1.3, 1.4]
reward: optimized        # weights of R: optimized (ARLR-O) or basic
