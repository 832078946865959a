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
    spheremap) echo "sky.exr -o out.exr --size 8 --input-layout latlong" ;;
    cubemap2sphere) echo "cube.exr -o out.exr --size 8" ;;
    shadowbake) echo "scene.json --light sun -o out.exr --size 16" ;;
    texrender) echo "scene.json -o out.png" ;;
  esac
}

# --- The EXAMPLES of the man pages ---------------------------------------------

# The programs an example may run.
EXAMPLE_PROGRAMS="$TEXKIT_TOOLS texkit-batch oiiotool iinfo idiff testtex maketx exrenvmap mkdir"

# man_example_blocks PAGE: the text of the .nf/.fi blocks of PAGE's EXAMPLES
# section, as the reader sees it (roff escapes decoded), lines ending in a
# backslash joined to the next.
man_example_blocks() {
  awk '/^\.SH /{p = ($2 == "EXAMPLES")} p' "$1" |
    awk '/^\.nf/{nf = 1; next} /^\.fi/{nf = 0; next} nf' |
    sed -e 's/\\-/-/g' -e "s/\\\\(aq/'/g" -e 's/\\(dq/"/g' -e 's/\\f[BIRP]//g' -e 's/\\&//g' -e 's/\\e/\\/g' |
    awk '{ if (held != "") { sub(/^[ \t]+/, ""); $0 = held " " $0 }
           if (sub(/[ \t]*\\$/, "")) { held = $0; next }
           held = ""; print }'
}

# man_example_commands PAGE: the command lines of PAGE's EXAMPLES, in order.
man_example_commands() {
  local line first
  man_example_blocks "$1" | while IFS= read -r line; do
    first=${line%% *}
    case " $EXAMPLE_PROGRAMS " in *" $first "*) printf '%s\n' "$line" ;; esac
  done
}

# example_outputs COMMAND: the files COMMAND says it writes: after -o (six
# faces for a % pattern, a texture a tile for a <UDIM> one), --levels-out (level 0), --contact-sheet and
# --depfile; the folder of mkdir -p.
example_outputs() {
  local -a w
  eval "w=($1)"
  local i f face
  for ((i = 1; i < ${#w[@]}; i++)); do
    case ${w[i - 1]} in
      -o | --contact-sheet | --depfile)
        f=${w[i]}
        if [[ $f == *%* && ${w[0]} != mipgen ]]; then
          for face in +X -X +Y -Y +Z -Z; do echo "${f//%/$face}"; done
        elif [[ $f == *"<UDIM>"* ]]; then  # a UDIM set: a texture a tile of the input's
          local in=${w[1]} t n
          for t in ${in//<UDIM>/[0-9][0-9][0-9][0-9]}; do
            n=${t#"${in%%<UDIM>*}"}
            echo "${f//<UDIM>/${n:0:4}}"
          done
        else
          echo "$f"
        fi ;;
      --levels-out) printf "${w[i]}\n" 0 ;;
    esac
  done
  [ "${w[0]}" = mkdir ] && echo "${w[${#w[@]} - 1]}/"
  return 0
}

# run_man_examples PAGE: runs every command of PAGE's EXAMPLES in the current
# folder, in order; each must exit 0 and write (anew) every file it names.
run_man_examples() {
  local page=$1 n=0 cmd f
  man_example_commands "$page" >commands.txt
  [ -s commands.txt ] || fail "$page: no EXAMPLES commands found"
  while IFS= read -r cmd; do
    example_outputs "$cmd" >outputs.txt
    while IFS= read -r f; do rm -rf "$f"; done <outputs.txt
    echo "\$ $cmd"
    bash -c "$cmd" >example_out.txt 2>example_err.txt </dev/null ||
      { cat example_out.txt example_err.txt; fail "$(basename "$page") EXAMPLES: '$cmd' failed"; }
    while IFS= read -r f; do
      if [[ $f == */ ]]; then [ -d "$f" ] || fail "'$cmd' made no folder $f"
      else [ -s "$f" ] || fail "'$cmd' did not write $f"; fi
    done <outputs.txt
    n=$((n + 1))
  done <commands.txt
  echo "$(basename "$page"): $n EXAMPLES commands ran"
}

# make_cross CUBE OUT: the horizontal cross (4N x 3N) of the W x 6W cube map
# CUBE (faces +X -X +Y -Y +Z -Z from the top), as cubemap2sphere(1) draws it:
# +Y above -Z; -X, -Z, +X, +Z across; -Y below -Z.
make_cross() {
  local n; n=$(iinfo "$1" | sed -E 's/.*: +([0-9]+) x.*/\1/')
  local f args=()
  for f in 0 1 2 3 4 5; do
    oiiotool "$1" --crop "${n}x${n}+0+$((n * f))" --origin +0+0 --fullpixels -o "$1.face$f.exr"
  done
  oiiotool "$1.face2.exr" --create "$((4 * n))x$((3 * n))" 3 --paste "+$n+0" \
    "$1.face1.exr" --swap --paste "+0+$n" "$1.face5.exr" --swap --paste "+$n+$n" \
    "$1.face0.exr" --swap --paste "+$((2 * n))+$n" "$1.face4.exr" --swap --paste "+$((3 * n))+$n" \
    "$1.face3.exr" --swap --paste "+$n+$((2 * n))" -d float -o "$2"
  rm -f "$1".face?.exr
  iinfo "$2" | grep -q ": *$((4 * n)) x *$((3 * n))," || fail "the cross $2 is not $((4 * n))x$((3 * n)): $(iinfo "$2")"
}

# make_two_space_config FILE: an OpenColorIO config of two colour spaces,
# scene_lin (the scene_linear role) and plain (data).
make_two_space_config() {
  cat >"$1" <<'OCIO'
ocio_profile_version: 2
roles:
  default: scene_lin
  scene_linear: scene_lin
  data: plain
colorspaces:
  - !<ColorSpace>
    name: scene_lin
  - !<ColorSpace>
    name: plain
    isdata: true
OCIO
}

# make_cube_forms LATLONG PREFIX: the environment LATLONG as a cube map in
# every form the tools read: PREFIX_+X.exr ... PREFIX_-Z.exr,
# PREFIX_cube.exr (16 x 96), PREFIX_cross.exr and PREFIX_cross.hdr (64 x 48).
make_cube_forms() {
  spheremap "$1" -o "$2_%.exr" --layout cube --size 16 -q
  spheremap "$1" -o "$2_cube.exr" --layout cube --size 16 -q
  make_cross "$2_cube.exr" "$2_cross.exr"
  oiiotool "$2_cross.exr" -o "$2_cross.hdr"
}

# make_room_scene FILE: a texrender(5) scene of a floor and an object named
# "ball" at (0, 1, 0), under a directional light, seen by a 32x24 camera.
make_room_scene() {
  cat >"$1" <<'JSON'
{"camera": {"position": [0, 1.5, 4], "look_at": [0, 1, 0]}, "image": {"width": 32, "height": 24},
 "lights": [{"type": "directional", "direction": [-1, -2, -1]}],
 "objects": [{"name": "floor", "type": "plane", "scale": [6, 1, 6]},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "scale": [0.5, 0.5, 0.5], "segments": 16},
             {"name": "box", "type": "cube", "translate": [1.5, 0.5, -1]}]}
JSON
}
