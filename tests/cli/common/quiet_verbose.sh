# -q and -v mean the same in every tool: a run that warns prints its
# warnings as "TOOL: warning: ..." lines; -q prints nothing at all (no
# warning, no progress); -v adds the per-stage log, a line
# "TOOL: STAGE: N/N in S s" as each stage ends, and what was written;
# without -v there is no such line.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
small_inputs
# Inputs that make each tool warn.
oiiotool --pattern checker:width=4:height=4:color1=1,1,1:color2=0,0,0 16x16 3 -d float -o mask.exr
oiiotool mask.exr --powc -1 -d float -o nan.exr  # 0^-1: infinite texels
oiiotool in.png -o flat.png
cat >warns.json <<'JSON'
{"camera": {"position": [0, 0, 3]}, "image": {"width": 16, "height": 16},
 "lights": [{"name": "sun", "type": "directional", "direction": [0, -1, 0]}],
 "objects": [{"name": "card", "type": "triangles",
              "positions": [[0, 0, 0], [1, 0, 0], [0, 0, -1], [1, 0, 0], [1, 0, -1], [0, 0, -1]],
              "stq": [[0, 0, 1], [1, 0, 1], [0, 1, 1], [0, 0, 1], [1, 0, 1], [0, 1, 1]]},
             {"type": "plane", "rotate": [90, 0, 0], "material": {"texture": "flat.png"}}]}
JSON
warning_run() {  # TOOL: the arguments of a run that warns (none for cubemap2sphere)
  case $1 in
    mipgen) echo "nan.exr -o out.exr --fixnan black" ;;
    bumpnormal) echo "--procedural perlin --size 16x16 --kind height -d uint8 -o out.png" ;;
    spheremap) echo "--scene warns.json --at 0,0,1 -o out.exr --size 16" ;;
    cubemap2sphere) base_args cubemap2sphere ;;
    shadowbake) echo "warns.json --light sun --bake-object card -o out.exr --size 16" ;;
    texrender) echo "warns.json -o out.png" ;;
  esac
}
stage_line='^%s: [a-z][a-z 0-9/]*: [0-9]+/[0-9]+ in [0-9]+\.[0-9]{2} s$'

for tool in $TEXKIT_TOOLS; do
  # shellcheck disable=SC2046
  set -- $(warning_run "$tool")
  expect_exit 0 "$tool" "$@"
  if [ "$tool" != cubemap2sphere ]; then
    grep -q "^$tool: warning: " err.txt || { cat err.txt; fail "$tool: no warning from '$*'"; }
  fi
  if grep -v "^$tool: warning: " err.txt; then fail "$tool: stderr holds more than warnings"; fi
  # shellcheck disable=SC2059
  if grep -qE "$(printf "$stage_line" "$tool")" err.txt; then fail "$tool: a stage logged without -v"; fi
  [ ! -s out.txt ] || fail "$tool: stdout is not empty"

  expect_exit 0 "$tool" "$@" -q
  [ ! -s err.txt ] || { cat err.txt; fail "$tool -q: stderr is not empty"; }
  expect_exit 0 "$tool" "$@" --quiet
  [ ! -s err.txt ] || { cat err.txt; fail "$tool --quiet: stderr is not empty"; }

  expect_exit 0 "$tool" "$@" -v
  # shellcheck disable=SC2059
  grep -qE "$(printf "$stage_line" "$tool")" err.txt || { cat err.txt; fail "$tool -v: no stage logged with its time"; }
  grep -q "^$tool: out\.[a-z]*: " err.txt || { cat err.txt; fail "$tool -v: does not say what was written"; }
  if grep -vE "^$tool: " err.txt; then fail "$tool -v: a line without the tool's name"; fi
  if [ "$tool" != cubemap2sphere ]; then
    grep -q "^$tool: warning: " err.txt || fail "$tool -v: the warning is gone"
  fi
  [ ! -s out.txt ] || fail "$tool -v: stdout is not empty"
  expect_exit 0 "$tool" "$@" --verbose -u
  grep -q "up to date" err.txt || { cat err.txt; fail "$tool -v -u: does not say the output is up to date"; }
  rm -f out.*
done
echo "-q and -v: the same in every tool"
