# Elliptical filtering (issue 26): texrender --sampling ewa on the receding
# checker plane against the truth, the pixel's area average of bilinear
# level 0 (16 x 16 samples a pixel at twice the size, box-filtered down: 32
# x 32 a pixel; 16 x 16 alone is 46 dB from it). The camera looks down far
# enough that the plane fills the frame, so that no geometric edge (which
# every filter aliases alike) and no horizon (which no supersampling
# converges on) is measured. EWA is at least 40 dB from the truth and
# closer than anisotropic; its bytes do not depend on --threads; a
# material's sampling is --sampling for that material; under
# magnification it is bilinear.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern checker:width=32:height=32 256x256 3 -d uint8 -o checker.png
mipgen checker.png -o checker.tx --wrap periodic
plane() {  # plane FILE WIDTH HEIGHT SAMPLES [MATERIAL_EXTRA]
  cat >"$1" <<JSON
{
  "camera": {"position": [0, 1, 3], "look_at": [0, -3.5, -5], "fov": 50},
  "image": {"width": $2, "height": $3, "background": [0.5, 0.6, 0.8], "samples": $4},
  "objects": [{"type": "plane", "scale": [100, 1, 100], "repeat": [50, 50],
               "material": {"texture": "checker.tx", "mode": "replace"${5:-}}}]
}
JSON
}
plane plane.json 320 180 1
plane truth.json 640 360 16
texrender truth.json -o truth_big.exr -d float --sampling bilinear --max-gib 4
oiiotool truth_big.exr --resize:filter=box 320x180 -o truth.exr
texrender plane.json -o ewa.exr -d float --sampling ewa
texrender plane.json -o aniso.exr -d float --sampling anisotropic
psnr_at_least truth.exr ewa.exr 40
ewa_db=$(psnr_of truth.exr ewa.exr) aniso_db=$(psnr_of truth.exr aniso.exr)
awk -v e="$ewa_db" -v a="$aniso_db" 'BEGIN {exit !(e >= a)}' ||
  fail "EWA ($ewa_db dB) is further from the truth than anisotropic ($aniso_db dB)"
echo "EWA $ewa_db dB, anisotropic $aniso_db dB from the truth"
# The same bytes whatever the thread count.
texrender plane.json -o ewa1.exr -d float --sampling ewa --threads 1
texrender plane.json -o ewa2.exr -d float --sampling ewa --threads 2
same_bytes ewa1.exr ewa2.exr
# A material's sampling over --sampling: "ewa" in the scene renders as
# --sampling ewa, whatever the command line says, and "trilinear" as the
# default; the level AOV follows it too.
plane material.json 320 180 1 ', "sampling": "ewa"'
texrender material.json -o material.exr -d float --sampling nearest
oiiotool ewa.exr material.exr --diff >/dev/null || fail "a material's sampling \"ewa\" is not --sampling ewa"
plane tri.json 320 180 1 ', "sampling": "trilinear"'
texrender tri.json -o tri.exr -d float --sampling ewa
texrender plane.json -o default.exr -d float
oiiotool default.exr tri.exr --diff >/dev/null || fail "a material's sampling \"trilinear\" is not the default"
plane bad.json 320 180 1 ', "sampling": "elliptic"'
expect_exit 1 texrender bad.json -o bad.exr
expect_one_line_error texrender sampling
expect_no_file bad.exr
# Under magnification (a texel spans a dozen pixels, looking down at the
# plane) EWA is bilinear.
cat >close.json <<'JSON'
{"camera": {"position": [0.1, 0.5, 0.2], "look_at": [0.1, 0, 0.2], "up": [0, 0, -1], "fov": 40},
 "image": {"width": 200, "height": 150, "background": [0, 0, 0]},
 "objects": [{"type": "plane", "scale": [4, 1, 4], "material": {"texture": "checker.tx", "mode": "replace"}}]}
JSON
texrender close.json -o close_bilinear.exr -d float --sampling bilinear
texrender close.json -o close_ewa.exr -d float --sampling ewa
psnr_at_least close_bilinear.exr close_ewa.exr 50
