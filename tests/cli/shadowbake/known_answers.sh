# Known answers of shadowbake's maps and shadow textures.
#  - The stored map: one float channel Z, worldtocamera, worldtoscreen,
#    textureformat "Shadow", no MIP levels; a point light's six faces as six
#    subimages of one file, or six % files with the same pixels.
#  - Analytic shadows: a sphere of radius 1 centred 2 above a plane, under a
#    directional light 30 degrees off the vertical, casts an ellipse with
#    semi-axes 1 and 1/cos 30 = 1.1547, area pi / cos 30 = 3.6276, centred
#    at x = 2 tan 30 = 1.1547 on the plane. The baked shadow texture's
#    shadowed area and centre match, up to the filter width.
#  - A closed box: a point light inside shadows nothing inside: every texel
#    of the box's own shadow texture is lit (no acne either).
source "$TEXKIT_CLI_LIB"
texel_stats() {  # FILE: "covered_area_fraction centroid_s centroid_t" of 1 - v
  oiiotool --dumpdata "$1" | awk -F'[(), :]+' '/Pixel/ {x=$3; y=$4; v=$5; o=1-v; n++; s+=o; sx+=o*(x+0.5); sy+=o*(y+0.5); if (x+1>w) w=x+1; if (y+1>h) h=y+1}
    END {printf "%.6f %.6f %.6f\n", s/n, sx/s/w, 1-sy/s/h}'
}
cat >ellipse.json <<'JSON'
{"lights": [{"name": "sun", "type": "directional", "direction": [0.5, -0.8660254037844386, 0], "shadow_bias": 0.005}],
 "objects": [{"name": "floor", "type": "plane", "scale": [8, 1, 8]},
             {"name": "ball", "type": "sphere", "scale": [2, 2, 2], "translate": [0, 2, 0], "segments": 256}]}
JSON
shadowbake ellipse.json --light sun -o sun.exr --size 512
iinfo -v sun.exr >info.txt
grep -q 'textureformat: "Shadow"' info.txt || fail "no textureformat Shadow"
grep -q 'channel list: Z$' info.txt || { cat info.txt; fail "not one channel Z"; }
grep -q 'float openexr' info.txt || fail "not float"
grep -qi 'worldtocamera' info.txt && grep -qi 'worldtoscreen' info.txt || fail "no light matrices"
grep -q 'MIP' info.txt && fail "a shadow map has no MIP levels"
shadowbake ellipse.json --light sun --bake-object floor -o floor.exr --size 512 --map-size 2048 --softness 1
read -r occ cs ct < <(texel_stats floor.exr)
# The floor is 8 x 8 = 64 world units: area = 64 occ; centre s = x/8 + 1/2.
awk -v o="$occ" 'BEGIN {a = 64 * o; want = 3.14159265 / 0.8660254; exit !(a > want * 0.99 && a < want * 1.01)}' ||
  fail "shadow area $(awk -v o="$occ" 'BEGIN {print 64 * o}') is not pi / cos 30 = 3.6276 (1%)"
awk -v s="$cs" -v t="$ct" 'BEGIN {ws = 1.1547005 / 8 + 0.5; exit !(s - ws < 0.001 && ws - s < 0.001 && t - 0.5 < 0.001 && 0.5 - t < 0.001)}' ||
  fail "shadow centre ($cs, $ct) is not (0.644338, 0.5) within 1/1000"
echo "ellipse: area $(awk -v o="$occ" 'BEGIN {print 64 * o}') (pi/cos30 = 3.627599), centre ($cs, $ct) (0.644338, 0.5)"
# Its extent along s: the shadowed texels on the row through the centre
# span 2 x 1.1547 / 8 of the texture (half-shadowed texels count half).
oiiotool floor.exr --cut 512x1+0+256 -o row.exr
span=$(oiiotool --dumpdata row.exr | awk -F'[(), :]+' '/Pixel/ {s += 1 - $5} END {print s / 512}')
awk -v s="$span" 'BEGIN {w = 2 * 1.1547005 / 8; exit !(s > w - 2/512 && s < w + 2/512)}' ||
  fail "the ellipse's major axis spans $span of s, not 0.288675 (within 2 texels)"

# A point light's map: six subimages, and the same six as % files.
cat >room.json <<'JSON'
{"lights": [{"name": "bulb", "type": "point", "position": [0.1, 0.2, -0.15], "shadow_bias": 0.005}],
 "objects": [{"name": "room", "type": "cube", "scale": [4, 3, 5]}]}
JSON
shadowbake room.json --light bulb -o bulb.exr --size 64
[ "$(iinfo -v -a bulb.exr | grep -c 'textureformat: "Shadow"')" -eq 6 ] || { iinfo -v -a bulb.exr; fail "not six Shadow subimages"; }
shadowbake room.json --light bulb -o 'bulb_%.exr' --size 64
for f in +X -X +Y -Y +Z -Z; do [ -f "bulb_$f.exr" ] || fail "no bulb_$f.exr"; done
i=0
for f in +X -X +Y -Y +Z -Z; do
  oiiotool bulb.exr --subimage $i -o sub.exr
  idiff -fail 0 sub.exr "bulb_$f.exr" >/dev/null || fail "subimage $i differs from bulb_$f.exr"
  i=$((i + 1))
done
# ... and inside the closed box nothing is shadowed: its walls' shadow
# texture is lit everywhere.
shadowbake room.json --light bulb --bake-object room -o walls.exr --size 128 --map-size 256 --softness 1 --padding 0
min=$(oiiotool walls.exr --printstats | awk '/Min:/ {print $2}')
awk -v m="$min" 'BEGIN {exit !(m >= 0.999)}' || fail "a wall texel of the closed box is shadowed (min $min)"
echo "closed box: darkest wall texel $min"

# Overlapping texture coordinates are found and reported with their
# fraction: two triangles mapped onto the same half of texture space.
cat >overlap.json <<'JSON'
{"lights": [{"name": "sun", "type": "directional", "direction": [0, -1, 0]}],
 "objects": [{"name": "card", "type": "triangles",
              "positions": [[0, 0, 0], [1, 0, 0], [0, 0, -1], [1, 0, 0], [1, 0, -1], [0, 0, -1]],
              "stq": [[0, 0, 1], [1, 0, 1], [0, 1, 1], [0, 0, 1], [1, 0, 1], [0, 1, 1]]}]}
JSON
shadowbake overlap.json --light sun --bake-object card -o card.exr --size 64 2>err.txt
grep -q "texture coordinates overlap" err.txt || { cat err.txt; fail "no warning of overlapping texture coordinates"; }
pct=$(grep -oE '[0-9.]+% of its covered texels' err.txt | grep -oE '^[0-9.]+')
awk -v p="$pct" 'BEGIN {exit !(p > 90 && p <= 100)}' || fail "overlap reported as $pct%, not nearly all covered texels"
shadowbake overlap.json --light sun --bake-object card -o card.exr --size 64 -q 2>err.txt
[ ! -s err.txt ] || fail "-q did not silence the warning"
