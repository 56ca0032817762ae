format: firescape-efficiency-constants
alpha: 2335.8336052005952
b: 1.3492828476735632
c: 7.9830435804953455
k: 9.824160331767654
beta: 0.9107428111574037
r_best: 16197.286052005986
r_worst: -7161.049999999969
y_worst: 0.05
y_best: 1.0
how:
  r_best: 'eq. 14: 60 people walking their shortest path out at their free speed (mean
    79.1 m, 60.1 s, 30.05 health lost to smoke), mean of 5 spawns (seeds 1000000..1000004),
    optimized weights'
  r_worst: 'greedy worst case (GWC): 8 fire slots x 6 random candidate cells, none
    robots, mean of 5 seeds (-1927.3, -5586.3, 220.5, -15130.2, -13381.8)'
  alpha: (R_b - R_w) / 10 (ours)
  b: 'key points: y(R_w) = y_worst and y(R_b) = y_best'
  c: 'key points: y(R_w) = y_worst and y(R_b) = y_best'
  k: 'median over 324 pairs judged equal (top-quartile R within the bottom quartile
    of h vs bottom-quartile R within the top quartile of h) of the 280 episodes pooled:
    none, greedy, planner, rlr, arlr, rlr-o-clone, arlr-o-clone x L1:drawn, L2:drawn,
    L3:drawn, L4:drawn, L5:drawn x seeds 1000000..1000007 (selection seeds)'
  beta: 'median unnormalised E of the 280 episodes pooled: none, greedy, planner,
    rlr, arlr, rlr-o-clone, arlr-o-clone x L1:drawn, L2:drawn, L3:drawn, L4:drawn,
    L5:drawn x seeds 1000000..1000007 (selection seeds), so E ~ 1 for a median episode
    (ours)'
  y_worst: key point 1 (given)
  y_best: key point 2 (given)
  building: Default building
  strategy: 'one calibration for every strategy: R_w with none robots, k and beta
    from none, greedy, planner, rlr, arlr, rlr-o-clone, arlr-o-clone'
  reward: R = cumulative group reward, optimized weights (eq. 5)
