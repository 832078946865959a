# The beauty image carries a coverage alpha (issue 11): with no background
# in the scene, A is the fraction of a pixel's samples where something was
# drawn and RGB is premultiplied by it, so that the render composited over a
# plate is the render with that plate as its background; with a background,
# A is 1. PNG, TIFF and OpenEXR alike; cube maps (--cubemap-at) have none.
source "$TEXKIT_CLI_LIB"
scene() {  # scene FILE BACKGROUND-JSON-OR-EMPTY
  cat >"$1" <<JSON
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
 "image": {"width": 48, "height": 32, "samples": 4 $2},
 "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
 "objects": [{"type": "sphere", "material": {"diffuse": [0.8, 0.5, 0.2]}}]}
JSON
}
scene clear.json ""
scene plate.json ', "background": [0.2, 0.3, 0.6]'
stat() {  # stat FILE CHANNEL Min|Max: one channel's statistic
  local i
  case $2 in R) i=3 ;; G) i=4 ;; B) i=5 ;; A) i=6 ;; esac
  oiiotool "$1" -d float -o stat.exr && oiiotool stat.exr --printstats | awk -v s="$3:" -v i="$i" '$2 == s {print $i}'
}
for ext in exr png tif; do
  expect_exit 0 texrender clear.json -o "clear.$ext"
  iinfo -v "clear.$ext" | grep -q "channel list: R, G, B, A" || fail "clear.$ext has no alpha"
  [ "$(stat "clear.$ext" A Min)" = 0.000000 ] || fail "clear.$ext: alpha is not 0 where nothing is drawn"
  [ "$(stat "clear.$ext" A Max)" = 1.000000 ] || fail "clear.$ext: alpha is not 1 on the sphere"
  expect_exit 0 texrender plate.json -o "plate.$ext"
  [ "$(stat "plate.$ext" A Min)" = 1.000000 ] || fail "plate.$ext: a background is not opaque"
done
# Edges are fractional: some alpha strictly between 0 and 1.
oiiotool clear.exr --ch A --absdiffc 0.5 --printstats | awk '/Stats Min:/ {exit !($3 < 0.49)}' ||
  fail "no pixel has a fractional coverage"
# Premultiplied: the render over a plate of the background's colour is the
# render with that background (the same samples, summed in another order).
oiiotool --pattern constant:color=0.2,0.3,0.6,1 48x32 4 -d float -o bg.exr
expect_exit 0 texrender clear.json -o clear_f.exr -d float
expect_exit 0 texrender plate.json -o plate_f.exr -d float
oiiotool clear_f.exr bg.exr --over --ch R,G,B -d float -o composited.exr
oiiotool plate_f.exr --ch R,G,B -d float -o plate_rgb.exr
idiff_ok composited.exr plate_rgb.exr -fail 1e-5
# A cube map of the scene has no alpha.
expect_exit 0 texrender clear.json -o cube.exr --cubemap-at 0,0,3 --size 8
iinfo -v cube.exr | grep -q "channel list: R, G, B$" || fail "a cube map has an alpha"
