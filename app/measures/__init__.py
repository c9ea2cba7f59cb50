"""The figures every table reports and how sure they are: per-episode metrics and the
operator-time model (``metrics``), and the bootstrap intervals over episodes, paired and
unpaired (``intervals``).

It imports nothing else of ``app``, so the simulator, the studies and the experiments
read a rate or a time the same way."""
