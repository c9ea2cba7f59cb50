"""The simulator, its scenes and the scenario files."""
