"""What the robot knows from its own sensing, and nothing else: a top-down occupancy map
built from its depth rays placed by its GPS + compass odometry.

It imports no simulator, no scene and no true map (an import contract keeps it so): what
it marks free or wall, it marks because a ray the robot cast says so. An operator new to a
building sees this map, and a simulated helper held to the same information plans on it."""
