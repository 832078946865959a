#!/usr/bin/env bash
# Runs one CLI test case: a bash script that sources lib.sh. The case gets a
# fresh, empty scratch folder as its working directory.
#   TEXKIT_BIN      folder of the built tools
#   TEXKIT_SRC      the source tree
#   TEXKIT_SCRATCH  the case's scratch folder (emptied here)
set -euo pipefail
script=$1
: "${TEXKIT_BIN:?}" "${TEXKIT_SRC:?}" "${TEXKIT_SCRATCH:?}"
rm -rf "$TEXKIT_SCRATCH"
mkdir -p "$TEXKIT_SCRATCH"
cd "$TEXKIT_SCRATCH"
export PATH="$TEXKIT_BIN:$PATH"
export TEXKIT_CLI_LIB="$TEXKIT_SRC/tests/cli/lib.sh"
unset OCIO
exec bash -euo pipefail "$script"
