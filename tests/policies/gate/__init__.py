"""The interaction policies (policies.gate): learned, counterfactual and adaptive gates."""
