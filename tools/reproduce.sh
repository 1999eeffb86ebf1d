#!/usr/bin/env bash
# The main job: reproduce the paper's figures and tables (executes every notebook,
# rewrites figures/, the tables in data/ and the study's tables in safenav/study/data/).
# It installs only what it runs: safenav with the notebooks extra, at the pinned versions.
source "$(dirname "${BASH_SOURCE[0]}")/_venv.sh" notebooks
python -m safenav reproduce "$@"
