# Experiment 2 (paper §V-B-2, Fig. 6): every strategy on every level, mean ± SEM of the six
# metrics, one-way ANOVA per level on randomly drawn episodes. Flags of `firescape experiment exp2`
# override these values.
experiment: exp2
strategies: [none, greedy, planner]
levels: [L1, L2, L3, L4, L5]
episodes: 200          # per strategy and level (the paper: at least 200)
seed: 0                # seeds seed .. seed + episodes - 1
anova_sample: 40       # episodes drawn per strategy for each level's ANOVA (the paper: 40)
anova_seed: 0
workers: 2             # processes (local) or Ray actors
backend: local         # local | ray
address: null          # a Ray cluster address; null starts a local Ray
building: null         # null = the shipped default building
population: null
metrics: [survival_rate, global_health, remaining_health, evacuation_time_s]
