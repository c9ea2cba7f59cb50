"""Pure drawing: the display frame (its border, HUD and aids), the display camera that
renders ahead of the operator's press, and the top-down map.

It imports no other room of the console: the robot, the replay and the page draw with it."""
