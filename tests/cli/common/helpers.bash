# Helpers shared by the cases of tests/cli/common (sourced after lib.sh; the
# .bash name keeps this file from being registered as a case).

# The six tools.
TEXKIT_TOOLS="mipgen bumpnormal spheremap cubemap2sphere shadowbake texrender"

# usage_says TOOL TEXT ARGS...: TOOL ARGS is a usage error (exit 2, one line
# "TOOL: error: ..." on stderr, nothing on stdout, no output or temporary
# left) whose line contains TEXT, and none of CLI11's own phrases.
usage_says() {
  local tool=$1 text=$2; shift 2
  expect_usage_error "$tool" "$@"
  [ ! -s out.txt ] || { cat out.txt; fail "'$tool $*': stdout is not empty"; }
  grep -qF -- "$text" err.txt || { cat err.txt; fail "'$tool $*': the error does not say '$text'"; }
  if grep -qE "not expected|Could not convert|required but received|not in \{|required [A-Z]+ missing|is required|Value .* not in range" err.txt; then
    cat err.txt; fail "'$tool $*': CLI11's own words got through"
  fi
}

# small_inputs: the files the tools' examples and sweeps name, all tiny.
#   in.png        16x16 8-bit sRGB
#   sky.exr       a 32x16 float lat-long map
#   cube.exr      a 8x48 float cube map, c_+X.exr ... c_-Z.exr its faces
#   scene.json    a floor and a ball under a sun, a spot (key) and a bulb
small_inputs() {
  oiiotool --pattern checker:width=4:height=4 16x16 3 -d uint8 -o in.png
  oiiotool --pattern fill:top=0.2,0.4,1.0:bottom=0.9,0.7,0.4 32x16 3 -d float -o sky.exr
  spheremap sky.exr -o cube.exr --layout cube --size 8 -q
  spheremap sky.exr -o 'c_%.exr' --layout cube --size 8 -q
  cat >scene.json <<'JSON'
{"camera": {"position": [0, 2, 5], "look_at": [0, 0.5, 0]}, "image": {"width": 32, "height": 24},
 "lights": [{"name": "sun", "type": "directional", "direction": [0.3, -1, 0.2]},
            {"name": "key", "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cone": 40},
            {"name": "bulb", "type": "point", "position": [0, 1.5, 1]}],
 "objects": [{"name": "floor", "type": "plane", "scale": [6, 1, 6]},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "segments": 16}]}
JSON
}

# base_args TOOL: arguments of a run of TOOL on small_inputs that succeeds.
base_args() {
  case $1 in
    mipgen) echo "in.png -o out.tx" ;;
    bumpnormal) echo "in.png -o out.png" ;;
    spheremap) echo "sky.exr -o out.exr --size 8" ;;
    cubemap2sphere) echo "cube.exr -o out.exr --size 8" ;;
    shadowbake) echo "scene.json --light sun -o out.exr --size 16" ;;
    texrender) echo "scene.json -o out.png" ;;
  esac
}
