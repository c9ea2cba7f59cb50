"""The study's questionnaires in a session: when a participant is asked (the desk of
questionnaires a fleet shares) and how each submitted page is recorded.

It may import the recording and the drawing; robots and the desk consult it."""
