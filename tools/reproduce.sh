#!/usr/bin/env bash
# The main job: reproduce the paper's figures and tables (executes every notebook,
# rewrites figures/ and the tables in data/).
source "$(dirname "${BASH_SOURCE[0]}")/_venv.sh"
python -m safenav reproduce "$@"
