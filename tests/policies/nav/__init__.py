"""The frozen navigation policy (policies.nav)."""
