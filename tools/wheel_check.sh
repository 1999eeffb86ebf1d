#!/usr/bin/env bash
# CI: prove that safenav works as a library installed from its wheel, outside the checkout.
#   bash tools/wheel_check.sh [pinned] [lowest]     (default: both)
# Builds the wheel, checks that it carries the package data, installs it into a fresh virtual
# environment in a temporary folder (never in the checkout) -- once at the versions of
# tools/constraints.txt ("pinned"), once at the lowest versions pyproject.toml's ranges allow
# ("lowest": tools/lowest_constraints.py pins every direct requirement to its floor) -- and runs
# tests/test_installed.py there, against the installed package: the paper map as package data,
# the README's quick start in an empty folder, the explorer, fig1-fig9, write_all into a folder
# of its own, a plan in world metres, and every lab executed.  Nothing is written into the checkout.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
python="${PYTHON:-python3}"
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(pinned lowest)
work="$(mktemp -d "${TMPDIR:-/tmp}/safenav-wheel.XXXXXX")"
trap 'rm -rf "$work"' EXIT
export MPLBACKEND=Agg PIP_DISABLE_PIP_VERSION_CHECK=1

echo "== building the wheel (in $work, from a copy of the source: nothing is written into the checkout)"
src="$work/src"
mkdir -p "$src"
if git -C "$top" rev-parse --git-dir >/dev/null 2>&1; then
  # the files git tracks and the new ones it does not ignore, as they are in the working tree
  (cd "$top" && git ls-files -z --cached --others --exclude-standard | xargs -0 tar -cf -) | tar -xf - -C "$src"
else
  cp -R "$top/." "$src"
fi
"$python" -m pip wheel --quiet --no-deps -w "$work/dist" "$src"
wheel="$(ls "$work"/dist/safenav-*.whl)"
"$python" - "$wheel" <<'PY'
import sys, zipfile
names = set(zipfile.ZipFile(sys.argv[1]).namelist())
need = ["safenav/paper/data/paper_env.txt", "safenav/study/data/study_outcomes.csv",
        "safenav/study/data/study_rows.csv.gz", "safenav/study/data/study_meta.json",
        "safenav/__init__.pyi"]
missing = [n for n in need if n not in names]
assert not missing, f"the wheel lacks {missing}"
print(f"   {sys.argv[1].rsplit('/', 1)[-1]}: {len(names)} files, package data included")
PY

for mode in "${modes[@]}"; do
  echo "== $mode: a fresh environment outside the checkout"
  env="$work/venv-$mode"
  "$python" -m venv "$env"
  "$env/bin/python" -m pip install --quiet --upgrade pip
  case "$mode" in
    pinned) constraints="$top/tools/constraints.txt" ;;
    lowest) constraints="$work/lowest.txt"
            "$python" "$top/tools/lowest_constraints.py" notebooks > "$constraints"
            echo "   floors: $(paste -sd' ' "$constraints")" ;;
    *) echo "unknown mode $mode (pinned or lowest)" >&2; exit 2 ;;
  esac
  "$env/bin/python" -m pip install --quiet -c "$constraints" "$wheel[notebooks]" pytest pytest-timeout
  "$env/bin/python" -c "import numpy, scipy, numba, matplotlib, pandas, safenav; print('   safenav', safenav.__version__, 'numpy', numpy.__version__, 'scipy', scipy.__version__, 'numba', numba.__version__, 'matplotlib', matplotlib.__version__, 'pandas', pandas.__version__)"
  run="$work/run-$mode"
  mkdir -p "$run/tests"
  cp "$top/tests/test_installed.py" "$run/tests/"
  cp "$top/README.md" "$run/"
  mkdir -p "$run/labs" && cp "$top"/notebooks/labs/0*.ipynb "$run/labs/"
  (cd "$run" && SAFENAV_LABS="$run/labs" SAFENAV_EXPECT_INSTALLED="$env" \
     "$env/bin/python" -m pytest -q -p no:cacheprovider --timeout 600 tests/test_installed.py)
done
echo "== the wheel works outside the checkout (${modes[*]})"
