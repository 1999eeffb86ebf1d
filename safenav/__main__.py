"""``python -m safenav``: the command line, :mod:`safenav.cli` (the ``safenav`` script points here too)."""
from safenav.cli import build_parser, main  # noqa: F401

if __name__ == "__main__":
    raise SystemExit(main())
