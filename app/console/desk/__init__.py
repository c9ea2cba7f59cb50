"""The operator desk: operators and their seats, the help queue, the fleet's controls and
the making of a session (its plan and its robots).

It may import a robot's life, the questionnaires, the recording and the drawing, and
knows nothing of HTTP: the browser edge calls it."""
