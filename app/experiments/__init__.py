"""Experiments built from runs: the paper's tables and plots, reproduced from the
shipped checkpoints and cached per run. They compose the runner with the learned
policies, so they sit above both (nothing below imports them)."""
