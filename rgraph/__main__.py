"""``python -m rgraph``."""

from .cli import main

main()
