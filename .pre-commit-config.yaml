# pre-commit install   (then every commit runs these; CI runs the same ruff through .ci/run)
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (lint, docstrings)
        entry: ruff check
        language: system
        types_or: [python, jupyter]
      - id: notebooks-executed
        name: notebooks are committed executed and without errors
        entry: python -m pytest -p no:cacheprovider -q tests/test_notebooks.py
        language: system
        files: ^notebooks/.*\.ipynb$
        pass_filenames: false
