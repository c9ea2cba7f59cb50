"""The step loop and its roles, the headless runner, lockstep play, statistics and the sealed split."""
