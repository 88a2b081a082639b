#!/usr/bin/env bash
# Install the workbench into .venv and start it: the browser UI on http://127.0.0.1:8080.
# Extra arguments go to `workbench`, e.g. `bash scripts/start.sh --play intercept_ball`.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "start: installing or updating .venv first (progress below; the first time about 30 s)" >&2
bash scripts/install.sh
echo "start: serving the workbench (the URL follows)" >&2
exec .venv/bin/workbench "$@"
