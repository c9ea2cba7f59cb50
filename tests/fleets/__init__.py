"""Tests of app/fleets: allocation, dealing a plan to robots, operator names."""
