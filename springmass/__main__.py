"""``python -m springmass``."""

from springmass.cli import main

main()
