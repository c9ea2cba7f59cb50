"""Study protocols and their reports."""
