"""Learned policies: the navigation policy and the interaction (help) gate, with their training."""
