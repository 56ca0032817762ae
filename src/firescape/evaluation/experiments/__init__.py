"""The paper's experiments on top of the episode runner: Experiment 1 (:mod:`.exp1`, with its
efficiency constants calibrated by :mod:`.efficiency`), Experiment 2 (:mod:`.exp2`), the reward
comparison (:mod:`.rewards`), the robustness test (:mod:`.robustness`: strategies against fire
sources, a greedy worst case per strategy among them), their statistics (:mod:`.statistics`) and
what they share about files (:mod:`.files`)."""
