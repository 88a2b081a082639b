#!/usr/bin/env bash
# Install everything the tests need (a venv with the workbench and its test extras, and
# Debian's Chromium for the browser tests), then run lint and the whole test suite.
# Extra arguments go to pytest, e.g. `bash scripts/test.sh -k params -x`.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -x /usr/bin/chromium ]; then
  echo "installing Chromium (Debian package) for the browser tests..."
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium >/dev/null
fi

bash scripts/install.sh test

.venv/bin/ruff check workbench skills tests bench
.venv/bin/vulture workbench skills tests bench scripts/vulture_whitelist.py --min-confidence 60  # dead code
.venv/bin/python -m pytest "$@"
