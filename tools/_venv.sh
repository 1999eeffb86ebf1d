# Sourced by the other scripts: make (once) and activate the project's virtual environment.
#   source tools/_venv.sh [EXTRAS]     EXTRAS: comma-separated extras of pyproject.toml
# The scripts name what they run: tools/reproduce.sh "notebooks", tools/test.sh
# "dev,notebooks,teaching"; without EXTRAS (a developer's shell) every extra is installed.
# Extras accumulate: an environment made for the tests keeps them when the main job runs.
# The environment lives in .venv/ at the top of the checkout; SAFENAV_VENV overrides the place.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${SAFENAV_VENV:-$top/.venv}"
stamp="$venv/.safenav-installed"
extras="${1:-notebooks,teaching,study,dev,bench}"
want="$(cat "$top/pyproject.toml" "$top/tools/constraints.txt" | sha256sum | cut -c1-16)"
if [ ! -x "$venv/bin/python" ]; then
  echo "== creating $venv"
  "${PYTHON:-python3}" -m venv "$venv"
fi
have_hash="$(sed -n 1p "$stamp" 2>/dev/null || true)"
have_extras="$(sed -n 2p "$stamp" 2>/dev/null || true)"
[ "$have_hash" = "$want" ] || have_extras=""
union="$(printf '%s,%s' "$have_extras" "$extras" | tr ',' '\n' | sed '/^$/d' | sort -u | paste -sd, -)"
if [ "$have_hash" != "$want" ] || [ "$union" != "$have_extras" ]; then
  echo "== installing safenav[$union] and its pinned dependencies into $venv"
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    -c "$top/tools/constraints.txt" -e "$top[$union]"
  if "$venv/bin/python" -c "import ipykernel" 2>/dev/null; then
    "$venv/bin/python" -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (safenav)" >/dev/null
  fi
  printf '%s\n%s\n' "$want" "$union" > "$stamp"
fi
export PATH="$venv/bin:$PATH"
# this environment, even when another one was active (IPython warns, and the warning fails the
# tests, when VIRTUAL_ENV names an environment other than the running Python's)
export VIRTUAL_ENV="$venv"
unset PYTHONHOME
cd "$top"
