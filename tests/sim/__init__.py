"""Tests of app/sim: the simulator and the Gymnasium environment."""
