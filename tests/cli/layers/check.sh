# The library's layers (issue 22, lib/texkit/CMakeLists.txt): the build's
# check (cmake/check_layers.cmake) passes on the tree, fails on an include
# that runs back up, on CLI11 outside cli, on OpenImageIO outside io's plugin
# and on a file outside every layer's folder, and docs/architecture.md holds
# the picture the build's targets draw.
source "$TEXKIT_CLI_LIB"
graph="$TEXKIT_BIN/../lib/texkit/layers.cmake"
[ -f "$graph" ] || fail "no layer graph at $graph (configure the build)"
lib="$TEXKIT_SRC/lib/texkit"
check() { cmake -DGRAPH="$graph" -DROOT="$1" -P "$TEXKIT_SRC/cmake/check_layers.cmake" >out.txt 2>&1; }

check "$lib" || { cat out.txt; fail "the tree breaks its layers"; }

# refuses FILE LINE TEXT: a copy of the tree with LINE added to FILE fails
# the check, with one line that names FILE and says TEXT.
refuses() {
  local file=$1 line=$2 text=$3
  rm -rf tree && cp -r "$lib" tree
  mkdir -p "tree/$(dirname "$file")"
  printf '%s\n' "$line" >>"tree/$file"
  if check "$PWD/tree"; then fail "the check passes with '$line' in $file"; fi
  grep -F "lib/texkit/$file" out.txt | grep -qF -- "$text" ||
    { cat out.txt; fail "the check does not say '$text' of $file"; }
}
refuses include/texkit/core/image.h '#include "texkit/cli/cli.h"' "layer cli is not below core"
refuses src/imaging/filter.cpp '#include "texkit/io/imageio.h"' "layer io is not below imaging"
refuses src/sys/files.cpp '#include "texkit/imaging/color.h"' "layer imaging is not below sys"
refuses src/ops/mipgen.cpp '#include <CLI/CLI.hpp>' "CLI11 belongs to the cli layer only"
refuses src/io/imageio.cpp '#include <OpenImageIO/imageio.h>' "OpenImageIO belongs to io's plugin only"
refuses src/stray.cpp '' "outside every layer's folder"

# The picture: what the graph draws is what docs/architecture.md shows,
# between its markers (regenerate it with the command the marker gives).
cmake -DGRAPH="$graph" -DDOC=layers.md -P "$TEXKIT_SRC/cmake/check_layers.cmake"
sed -n '/^<!-- layers: begin/,/^<!-- layers: end/p' "$TEXKIT_SRC/docs/architecture.md" | sed '1d;$d' >documented.md
[ -s documented.md ] || fail "docs/architecture.md has no layers block"
diff -u documented.md layers.md || fail "docs/architecture.md's layers differ from the build's (regenerate them: see its marker)"
echo "layers: checked, 6 breaks refused, picture current"
