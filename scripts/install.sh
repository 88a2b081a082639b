#!/usr/bin/env bash
# Make .venv (if missing) and install the workbench into it, editable, saying what it does.
# `install.sh test` adds the test extras. Uses uv when it can (seconds), pip otherwise. The install
# compiles the simulator's C code: it needs a C compiler (cc/gcc, or CC) and Python's headers.
# Progress goes to stderr, one line a step with the seconds it took (the first install takes
# about half a minute: the dependencies are downloaded and the C extension is built).
set -euo pipefail
cd "$(dirname "$0")/.."
extras=""; [ "${1:-}" = "test" ] && extras="[test]"
t0=$SECONDS
say() { echo "install: $*" >&2; }
took() { say "$1 ($((SECONDS - t0)) s so far)"; }

# `uv --version`, not `command -v uv`: a pyenv shim answers the latter even where uv is not installed.
if ! uv --version >/dev/null 2>&1; then
  say "getting uv (a fast installer) with pip..."
  python3 -m pip install -q uv >/dev/null 2>&1 || say "no uv: installing with pip instead (slower)"
fi
fresh=0; [ -x .venv/bin/python ] || fresh=1
if uv --version >/dev/null 2>&1; then
  if [ "$fresh" = 1 ]; then say "creating .venv..."; uv venv -q .venv; fi
  say "installing the workbench${extras:+ with the test extras} into .venv (dependencies, then the simulator's C code)..."
  # uv's own summary lines (resolved, prepared, installed) say how far it got; -q would hide them.
  VIRTUAL_ENV="$PWD/.venv" uv pip install -e ".${extras}" 2>&1 | sed -u 's/^/install:   /' >&2
else
  if [ "$fresh" = 1 ]; then say "creating .venv..."; python3 -m venv .venv; fi
  say "installing the workbench${extras:+ with the test extras} into .venv with pip (a minute or two the first time)..."
  set +e  # pip's status, not the filter's: the filter shows one line a package
  .venv/bin/pip install --progress-bar off -e ".${extras}" 2>&1 \
    | grep --line-buffered -E '^(Collecting|Building|Successfully|ERROR|error|  )' | sed -u 's/^/install:   /' >&2
  status=${PIPESTATUS[0]}
  set -e
  [ "$status" = 0 ] || { say "pip failed (see above)"; exit 1; }
fi
# The install built the simulator's C code (workbench/sim/native.c, through setup.py) beside the
# sources, or stopped saying why; check that this Python loads it.
.venv/bin/python -c "
import sys
try:
    import workbench.sim.native
except ImportError as exc:
    sys.exit(f'install.sh: {exc}')
"
took "done"
