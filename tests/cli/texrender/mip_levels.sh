# Williams' level selection through the whole renderer: a textured square
# seen face-on at 1 texel per pixel picks level 0, at 4 texels per pixel
# level 2; exercise 12.11's 512x512 texture with a 4x4-texel pre-image
# (a 128x128 image) picks level 2 (the chapter's i = 3). Face-on at 1 texel
# per pixel, the image is the texture itself. Same bytes whatever --threads.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern checker:width=32:height=32 256x256 3 -d uint8 -o checker.png
mipgen checker.png -o checker.tx --wrap periodic
oiiotool --pattern checker:width=16:height=16 512x512 3 -d uint8 -o c512.png
mipgen c512.png -o c512.tx --wrap periodic
scene() {  # scene FILE TEXTURE SIZE
  cat >"$1" <<JSON
{
  "camera": {"position": [0, 5, 0], "look_at": [0, 0, 0], "up": [0, 0, -1],
             "projection": "orthographic", "height": 1},
  "image": {"width": $3, "height": $3},
  "objects": [{"type": "plane", "material": {"texture": "$2", "mode": "replace"}}]
}
JSON
}
scene l0.json checker.tx 256
scene l2.json checker.tx 64
scene ex1211.json c512.tx 128
for s in l0 l2 ex1211; do texrender $s.json -o $s.exr --aov miplevel -d float; done
oiiotool l0.exr --printstats | grep -q "Stats Min: 0.000000" || fail "1 texel/pixel is not level 0"
oiiotool l0.exr --printstats | grep -q "Stats Max: 0.000000" || fail "1 texel/pixel is not level 0"
oiiotool l2.exr --printstats | grep -q "Stats Min: 2.000000" || fail "4 texels/pixel is not level 2"
oiiotool l2.exr --printstats | grep -q "Stats Max: 2.000000" || fail "4 texels/pixel is not level 2"
oiiotool ex1211.exr --printstats | grep -q "Stats Avg: 2.000000" || fail "exercise 12.11: not level 2"
texrender l0.json -o face.png
oiiotool face.png --ch R,G,B -o face_rgb.png  # (the render's coverage alpha is 1 here)
idiff_ok face_rgb.png checker.png -fail 0
texrender l0.json -o t1.png --threads 1
texrender l0.json -o t2.png --threads 2
same_bytes t1.png t2.png
