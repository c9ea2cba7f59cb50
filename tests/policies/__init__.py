"""The nav policy, the interaction policies and gates, batched inference."""
