"""The small tools every room uses and that know nothing of the project's concepts:
atomic file writes, logging setup, progress bars, YAML reading with line numbers, the
plugin registry, seed streams, the sealed split's ledger, package resources, a batch
job's CPU priority, setting fields' help and limits, and the loopback address checks.

It imports nothing else of ``app``: everything else may import it."""
