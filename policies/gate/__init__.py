"""The interaction policy (when to ask for help), its PPO training, and the baseline gates."""
