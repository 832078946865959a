# OBJ files as exporters write them (issue 11): each folder of
# tests/cli/texrender/obj/ holds an OBJ (and its MTL) in the style of one
# exporter or asset library, and case.txt, what texrender must make of it:
#
#   about: TEXT            what the case is (not read)
#   from: CASE             the OBJ and MTL files of another case
#   make: PATH R,G,B       an 8 x 8 texture of that colour at PATH (.png, .jpg)
#   normal: PATH           a flat normal map (bumpnormal) at PATH
#   material: JSON         the scene object's own material
#   light: X,Y,Z          a directional light shining along X,Y,Z (else
#                          unlit: pixels are Kd x map)
#   pixel: X Y R,G,B       the linear render's pixel (from the top left), +-0.02
#   warning: TEXT          a warning line holding TEXT; as many lines as these
#   error: TEXT            exit 1 with one error line holding TEXT
#   golden: FILE           the render matches FILE in the case's folder
#                          (TEXKIT_UPDATE_GOLDENS=1 writes it)
#
# The scene: an orthographic camera on +z looking at [-1.1, 1.1]^2, 32 x 32.
# The corpus's quads are x in [-1, 0] (left, pixel 8 16) and [0, 1] (right,
# pixel 24 16). Warnings of textures without MIP levels (the corpus's plain
# PNGs and JPEGs) are not what is tested, and are left out of the count.
source "$TEXKIT_CLI_LIB"
corpus="$TEXKIT_SRC/tests/cli/texrender/obj"

# pixel_ok X Y R,G,B: pixel (X, Y) of pixels.txt (oiiotool --dumpdata).
pixel_ok() {
  local got
  got=$(awk -v at="($1, $2):" '$1 == "Pixel" && $2 " " $3 == at {print $4, $5, $6}' pixels.txt)
  awk -v got="$got" -v want="$3" 'BEGIN {
    n = split(got, g, " "); split(want, w, ",")
    if (n != 3) exit 1
    for (i = 1; i <= 3; i++) if (g[i] - w[i] > 0.02 || w[i] - g[i] > 0.02) exit 1
  }' || fail "$case: pixel ($1, $2) is ($got), expected ($3)"
}

# write_scene OBJ MATERIAL LIGHT
write_scene() {
  local material="" lights=""
  [ -z "$2" ] || material=", \"material\": $2"
  [ -z "$3" ] || lights="\"lights\": [{\"type\": \"directional\", \"direction\": [$3]}],"
  cat >scene.json <<JSON
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "projection": "orthographic", "height": 2.2},
 "image": {"width": 32, "height": 32}, $lights
 "objects": [{"type": "obj", "file": "$1"$material}]}
JSON
}

# The case's inputs: its files (or another case's), the maps it asks for.
prepare_case() {
  local from key value path color
  from=$(sed -n 's/^from: //p' "$corpus/$case/case.txt")
  [ -z "$from" ] || cp -r "$corpus/$from/." .
  cp -r "$corpus/$case/." .
  while IFS= read -r line; do
    key=${line%%: *} value=${line#*: }
    case $key in
      make)
        path=${value% *} color=${value##* }
        made="$maps/$color.${path##*.}"
        [ -f "$made" ] || oiiotool --pattern "constant:color=$color" 8x8 3 -d uint8 -o "$made"
        mkdir -p "$(dirname "$path")"
        cp "$made" "$path" ;;
      normal)
        [ -f "$maps/normal.png" ] || {
          oiiotool --pattern constant:color=0.5 8x8 1 -d uint8 -o "$maps/flat_height.png"
          bumpnormal "$maps/flat_height.png" -o "$maps/normal.png"
        }
        mkdir -p "$(dirname "$value")"
        cp "$maps/normal.png" "$value" ;;
    esac
  done <case.txt
}

run_case() {
  local obj material light want_error warnings golden
  prepare_case
  obj=$(find . -maxdepth 1 -name '*.obj' -printf '%f\n' | head -1)
  [ -n "$obj" ] || fail "$case: no .obj file"
  material=$(sed -n 's/^material: //p' case.txt)
  light=$(sed -n 's/^light: //p' case.txt)
  want_error=$(sed -n 's/^error: //p' case.txt)
  write_scene "$obj" "$material" "$light"
  if [ -n "$want_error" ]; then
    expect_exit 1 texrender scene.json -o out.exr -d float
    expect_one_line_error texrender "$want_error"
    expect_no_file out.exr
    return
  fi
  expect_exit 0 texrender scene.json -o out.exr -d float
  grep -v 'has no MIP levels' err.txt >warnings.txt || true
  grep -v '^texrender: warning: ' warnings.txt && fail "$case: stderr holds more than warnings"
  warnings=$(grep -c '^warning: ' case.txt || true)
  [ "$(wc -l <warnings.txt)" -eq "$warnings" ] ||
    { cat warnings.txt; fail "$case: $(wc -l <warnings.txt) warning lines, expected $warnings"; }
  ! grep -q '^pixel: ' case.txt || oiiotool --dumpdata out.exr >pixels.txt
  while IFS= read -r line; do
    case ${line%%: *} in
      warning) grep -qF -- "${line#warning: }" warnings.txt || { cat warnings.txt; fail "$case: no warning '${line#warning: }'"; } ;;
      pixel) pixel_ok ${line#pixel: } ;;
      golden)
        golden="$corpus/$case/${line#golden: }"
        oiiotool out.exr $(colour_only out.exr) -o out_rgb.exr  # (the colour; the alpha is alpha.sh's)
        if updating_goldens; then
          oiiotool out_rgb.exr -d uint8 -o "$golden"
          echo "updated golden $golden"
        else  # (within half an 8-bit code of the golden's values)
          idiff_ok out_rgb.exr "$golden" -fail 0.004
        fi ;;
    esac
  done <case.txt
  # -q silences the warnings, and nothing else changes.
  if [ "$warnings" -gt 0 ]; then
    expect_exit 0 texrender scene.json -o quiet.exr -d float -q
    [ ! -s err.txt ] || { cat err.txt; fail "$case: -q left something on stderr"; }
    same_bytes quiet.exr out.exr
  fi
}

maps=$PWD/maps  # (each map made once, copied where the cases want it)
mkdir -p "$maps"
cases=0
for dir in "$corpus"/*/; do
  case=$(basename "$dir")
  rm -rf "$case" && mkdir "$case"
  (cd "$case" && run_case) || exit 1
  echo "ok: $case"
  cases=$((cases + 1))
done
[ "$cases" -ge 10 ] || fail "only $cases cases in $corpus"
