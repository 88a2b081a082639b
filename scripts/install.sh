#!/usr/bin/env bash
# Make .venv (if missing) and install the workbench into it, editable.
# `install.sh test` adds the test extras. Uses uv when it can (seconds), pip otherwise. The install
# compiles the simulator's C code: it needs a C compiler (cc/gcc, or CC) and Python's headers.
set -euo pipefail
cd "$(dirname "$0")/.."
extras=""; [ "${1:-}" = "test" ] && extras="[test]"

# `uv --version`, not `command -v uv`: a pyenv shim answers the latter even where uv is not installed.
if ! uv --version >/dev/null 2>&1; then
  python3 -m pip install -q uv >/dev/null 2>&1 || true
fi
if uv --version >/dev/null 2>&1; then
  [ -x .venv/bin/python ] || uv venv -q .venv
  VIRTUAL_ENV="$PWD/.venv" uv pip install -q -e ".${extras}"
else
  [ -x .venv/bin/python ] || python3 -m venv .venv
  .venv/bin/pip install -q -e ".${extras}"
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
