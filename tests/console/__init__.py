"""The console's rooms end to end: the browser edge, the desk, robots, the recording, studies in a session."""
