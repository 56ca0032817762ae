# The robustness test (issue 26, step 5): does adversarial training make the robots robust, as the
# paper claims? Every strategy meets every fire source on the same seeds (paired by seed): random
# fire, levels (":drawn": the spread drawn per seed), trained fire agents
# (fire-agent:NAME[:deterministic], NAME a shipped agent or the path of a fire_agent.pt, a checkpoint
# or a run folder, e.g. fire-agent:runs/stage1/arlr-o-scratch-s0, ARLR-O's co-trained adversary) and
# gwc (gwc:K), the greedy worst case searched against each strategy itself. The drop from `baseline`
# to each source, paired by seed, and for each pair [a, b] of `compare` whether a's drop is smaller
# than b's (bootstrap interval, Wilcoxon signed-rank p). Flags of `firescape experiment robustness`
# override these values; a rerun with the same --out plays only the missing episodes.
#   firescape experiment robustness --config configs/experiments/robustness.yaml --out results/robustness
experiment: robustness
# rlr, arlr (the optimized reward), rlr-b, arlr-b (the basic reward): from scratch; *-clone: the planner's clones; lookahead-oracle: the planner with rollouts
# on the true future (an upper bound on what the robots' decisions can add), which cannot play
# external fire (fire agents, gwc: their sources are chosen as the episode goes): the report marks
# those cells "not playable"
strategies: [none, greedy, planner, rlr, arlr, rlr-b, arlr-b, rlr-o-clone, arlr-o-clone, rlr-b-clone, arlr-b-clone, lookahead-oracle]
# at most this many seeds (seed .. seed + N - 1, a prefix of the others': pairing by seed holds) for a
# slow strategy: lookahead-oracle takes about 26 s an episode on one core (docs/measured/lookahead.md)
strategy_episodes: {lookahead-oracle: 20}
sources: [random, L5, L5:drawn, fire-agent:vs-greedy, fire-agent:vs-planner, fire-agent:vs-rlr, fire-agent:vs-arlr, fire-agent:vs-rlr-b, fire-agent:vs-rlr-o-clone, fire-agent:vs-arlr-o-clone, fire-agent:vs-rlr-b-clone, fire-agent:vs-arlr-b-clone, fire-agent:arlr-o-adversary, fire-agent:arlr-b-adversary, gwc]
baseline: random         # the drops are measured from this source
episodes: 200            # seeds per strategy and source: seed .. seed + episodes - 1 (the table seeds)
seed: 0
# A gwc episode is a search of 8 x K + 2 episodes (K = 6 for 'gwc': 50 episodes; about 50 times a
# plain episode's cost, docs/measured/robustness.md), so its seeds are counted apart: seed ..
# seed + gwc_episodes - 1, paired with the others' first seeds. null: the same as episodes.
gwc_episodes: 40
compare: [[arlr, rlr], [arlr-b, rlr-b], [arlr-o-clone, rlr-o-clone], [arlr-b-clone, rlr-b-clone]]  # [a, b]: per seed, a's drop minus b's; negative: a lost less than b
workers: 1
building: null           # null = the shipped default building
population: null
reward: optimized        # the weights of R (group_return), which the gwc search minimises
# E (eq. 12) per cell, every episode scored from its R and h with one calibration for all strategies:
# Experiment 1's, fitted on the selection seeds (a path from where the command runs; null: no E)
constants: docs/measured/exp1_constants.yaml
bootstrap_samples: 10000
bootstrap_seed: 0
