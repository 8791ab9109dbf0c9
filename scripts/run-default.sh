#!/usr/bin/env bash
# Quick-start command 1: install what is missing, build Release into build/, run the default job.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
cd "$root"
./build/rebay run cases/naca0012
