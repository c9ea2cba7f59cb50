"""Tests of app/scenarios: the scene format, the generator, the splits and their files."""
