#!/usr/bin/env bash
# Fails when a C++ file of the project is not as clang-format (the project's .clang-format)
# writes it. CI runs it first (.ci/run); `clang-format -i FILE` fixes a file.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run --Werror
echo "clang-format: $(git ls-files '*.cpp' '*.h' | wc -l) files clean"
