#!/bin/sh
# Regenerates the paper-case hydrodynamic databases of campaigns/hydro/ with the panel solver:
#   ctv25_pile.*   CTV + fixed 6 m monopile (added mass, damping, excitation with interaction)
#   ctv25_alone.*  CTV alone (same mesh and position; mean drift by the far-field method, .8)
# Usage: campaigns/hydro/regenerate.sh [CTVSIM]   (default: build/release/bin/ctvsim)
# The run files hold every input (geometry, panel counts, periods, headings, depth); the output
# prefixes are relative to them, so the files land next to this script. Both runs together take
# about 15 CPU-minutes (117 periods, 37 headings, parallel over periods); see
# docs/paper-case/hydro.md for the mesh and the grid.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
ctvsim=${1:-"$here/../../build/release/bin/ctvsim"}
"$ctvsim" bem "$here/ctv25_pile.json"
"$ctvsim" bem "$here/ctv25_alone.json"
