#!/usr/bin/env bash
# Quick-start command 2: install what is missing, build Release into build/, run the whole test suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j "${REBAY_JOBS:-$(nproc)}"
