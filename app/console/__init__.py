"""The operator console: a live session loop, its SQLite recording, the FastAPI API and the viser page."""
