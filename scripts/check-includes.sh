#!/usr/bin/env bash
# Fails when a project #include crosses the architecture (README "Layout"): core/ includes only
# core/; formats/ core/ and formats/; an importer never an exporter and an exporter never an
# importer; no library includes cli/ or tests/. A folder's private headers (*_internal.h,
# *_steps.h) are included only from their own folder and from tests/ and bench/, which test
# its steps. CI runs it beside the formatting check (.ci/run).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
git grep -n -E '^#include "[^"]+"' -- '*.cpp' '*.h' | awk '
  {
    split($0, parts, ":"); file = parts[1]; line = parts[2]
    header = $0; sub(/^[^"]*"/, "", header); sub(/".*/, "", header)
    n = split(file, from, "/"); split(header, to, "/")
    area = from[1]; target = to[1]
    folder = file; sub(/\/[^\/]*$/, "", folder)
    own = header; sub(/\/[^\/]*$/, "", own)
    allowed["core"] = " core "
    allowed["formats"] = " core formats "
    allowed["importers"] = " core formats importers "
    allowed["exporters"] = " core formats exporters "
    why = ""
    if ((area in allowed) && index(allowed[area], " " target " ") == 0 && index(header, "/") > 0)
      why = area "/ may not include " target "/"
    else if (header ~ /_(internal|steps)\.h$/ && own != folder && area != "tests" && area != "bench")
      why = "a private header of " own "/"
    if (why != "") { print file ":" line ": #include \"" header "\": " why; bad++ }
  }
  END { exit bad > 0 }' || { echo "check-includes: the includes above cross the layout" >&2; exit 1; }
echo "check-includes: $(git ls-files '*.cpp' '*.h' | wc -l) files keep the layout"
