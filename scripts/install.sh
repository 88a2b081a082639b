#!/usr/bin/env bash
# Make .venv (if missing) and install the workbench into it, editable.
# `install.sh test` adds the test extras. Uses uv when it can (seconds), pip otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
extras=""; [ "${1:-}" = "test" ] && extras="[test]"

if ! command -v uv >/dev/null 2>&1; then
  python3 -m pip install -q uv >/dev/null 2>&1 || true
fi
if command -v uv >/dev/null 2>&1; then
  [ -x .venv/bin/python ] || uv venv -q .venv
  VIRTUAL_ENV="$PWD/.venv" uv pip install -q -e ".${extras}"
else
  [ -x .venv/bin/python ] || python3 -m venv .venv
  .venv/bin/pip install -q -e ".${extras}"
fi
# Build the simulator's C hot paths now (workbench/sim/native.c, cached per machine) rather than at
# the first run; without a C compiler the workbench says so and runs its Python versions.
.venv/bin/python -c "from workbench.sim import native; native.library()"
