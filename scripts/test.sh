#!/usr/bin/env bash
# Set-up command 2: install what is missing, build the sanitize preset (assertions on,
# AddressSanitizer and UndefinedBehaviorSanitizer, -O1 with line tables: docs/testing.md) and run
# every test with ctest (the Python tools' .venv too: tests/reference needs Mitsuba 3).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
svogi_install_python_tools  # tests/reference runs Mitsuba 3 from .venv
cd "$svogi_root"
cmake --preset sanitize
cmake --build --preset sanitize
ctest --preset sanitize -j2 "$@"
