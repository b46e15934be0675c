"""``python -m rgraph``."""

from ._cli import main

main()
