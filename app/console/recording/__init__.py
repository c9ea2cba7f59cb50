"""The recording: the SQLite store, its rows and columns, the episode recorder a robot
writes through, replay, the CSV and interventions exports, and the operator model fitted
from what was recorded.

It may import only the drawing (a replay re-renders frames); every room above writes or
reads through it, and what it keeps is the shape of a row, never a live object."""
