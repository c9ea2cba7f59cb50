"""The project's own promises: contracts, docs, packaging, README commands, examples."""
