#!/usr/bin/env bash
# Run every test: unit and property tests, doctests, the Moving AI suite
# (skipped with a reason when ../shared is absent) and the notebooks under nbval (strict).
source "$(dirname "${BASH_SOURCE[0]}")/_venv.sh" dev,notebooks,teaching,study
workers="${SAFENAV_TEST_WORKERS:-$(nproc)}"
python -m pytest -p no:cacheprovider -n "$workers" --dist loadfile \
  --doctest-modules safenav tests \
  --nbval notebooks --nbval-sanitize-with notebooks/nbval_sanitize.cfg \
  "$@"
