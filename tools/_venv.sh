# Sourced by the other scripts: make (once) and activate the project's virtual environment.
# The environment lives in .venv/ at the top of the checkout; SAFENAV_VENV overrides the place.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${SAFENAV_VENV:-$top/.venv}"
stamp="$venv/.safenav-installed"
want="$(cat "$top/pyproject.toml" "$top/tools/constraints.txt" | sha256sum | cut -c1-16)"
if [ ! -x "$venv/bin/python" ]; then
  echo "== creating $venv"
  "${PYTHON:-python3}" -m venv "$venv"
fi
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "== installing safenav and its pinned dependencies into $venv"
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    -c "$top/tools/constraints.txt" -e "$top[all]"
  "$venv/bin/python" -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (safenav)" >/dev/null
  echo "$want" > "$stamp"
fi
export PATH="$venv/bin:$PATH"
# this environment, even when another one was active (IPython warns, and the warning fails the
# tests, when VIRTUAL_ENV names an environment other than the running Python's)
export VIRTUAL_ENV="$venv"
unset PYTHONHOME
cd "$top"
