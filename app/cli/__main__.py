"""``python -m app.cli``: the ``askhelp`` command."""

from app.cli import main

main()
