"""The operator console: robots that play their sessions, the operator desk that routes the operator's
input to them, their SQLite recording, the FastAPI API and the viser page."""
