"""The robot's own map from its depth rays."""
