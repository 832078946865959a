# texrender against OpenGL's fixed-function pipeline (Mesa's llvmpipe through
# OSMesa: tests/reference/glref.cpp renders the same scene files): at least
# 35 dB PSNR where the GL specification defines the result:
#   - a trilinear-filtered checkerboard plane receding to the horizon;
#   - a Gouraud-lit textured sphere (two lights, specular) with MODULATE,
#     DECAL and BLEND, beside a flat-shaded cube;
#   - a sphere reflecting a sphere map, and one reflecting a cube map.
source "$TEXKIT_CLI_LIB"
glref=${TEXKIT_GLREF:?}
oiiotool --pattern checker:width=32:height=32 256x256 3 -d uint8 -o checker.png
mipgen checker.png -o checker.tx --wrap periodic
cat >plane.json <<'JSON'
{
  "camera": {"position": [0, 1, 3], "look_at": [0, 0, -5], "fov": 50},
  "image": {"width": 320, "height": 180, "background": [0.5, 0.6, 0.8]},
  "objects": [{"type": "plane", "scale": [100, 1, 100], "repeat": [50, 50],
               "material": {"texture": "checker.tx", "mode": "replace"}}]
}
JSON
"$glref" plane.json gl_plane.exr || fail "glref"
texrender plane.json -o tr_plane.exr -d float
psnr_at_least gl_plane.exr tr_plane.exr 35
oiiotool --pattern checker:width=16:height=16:color1=0.9,0.2,0.1:color2=0.1,0.3,0.9 128x128 3 -d uint8 -o cc.png
mipgen cc.png -o cc.tx --wrap periodic
for mode in modulate decal blend; do
  cat >"sphere_$mode.json" <<JSON
{
  "camera": {"position": [0, 0.5, 3], "look_at": [0, 0, 0], "fov": 40},
  "image": {"width": 200, "height": 200, "background": [0, 0, 0]},
  "ambient": [0.15, 0.15, 0.15],
  "lights": [{"type": "directional", "direction": [-1, -1, -1]},
             {"type": "point", "position": [3, 2, 4], "color": [0.4, 0.4, 0.3]}],
  "objects": [{"type": "sphere", "scale": [2, 2, 2], "segments": 48,
               "material": {"texture": "cc.tx", "mode": "$mode", "diffuse": [0.9, 0.9, 0.9],
                            "specular": [0.5, 0.5, 0.5], "shininess": 20,
                            "blend_color": [0.2, 1, 0.2]}},
              {"type": "cube", "translate": [1.2, -0.6, -1], "scale": [0.6, 0.6, 0.6],
               "rotate": [20, 30, 0], "material": {"diffuse": [0.8, 0.7, 0.2], "shading": "flat"}}]
}
JSON
  "$glref" "sphere_$mode.json" "gl_$mode.exr" || fail "glref $mode"
  texrender "sphere_$mode.json" -o "tr_$mode.exr" -d float
  psnr_at_least "gl_$mode.exr" "tr_$mode.exr" 35
done
# A mirror sphere reflecting a sphere map (GL_SPHERE_MAP, eye space) and a
# cube map (GL_REFLECTION_MAP, world space) of an LDR sky (GL's 8-bit
# textures clamp HDR; texrender does not).
make_sky sky_hdr.exr 512
oiiotool sky_hdr.exr --mulc 0.45 -o sky.exr
spheremap sky.exr -o sky_sphere.exr --size 256
spheremap sky.exr -o sky_cube.exr --layout cube --size 128
for env in sky_sphere sky_cube; do
  mirror_sphere_scene "mirror_$env.json" "$env.exr" 64
  "$glref" "mirror_$env.json" "gl_$env.exr" || fail "glref $env"
  texrender "mirror_$env.json" -o "tr_$env.exr" -d float
  psnr_at_least "gl_$env.exr" "tr_$env.exr" 35
done
# GL's cube faces filled from the lat-long that spheremap made the cube map
# from (OpenEXR's LatLongMap and GL's face table, no texkit lookup): checks
# spheremap's faces and texrender's cube lookup together.
"$glref" mirror_sky_cube.json gl_sky_cube_ll.exr sky.exr || fail "glref sky_cube from sky.exr"
psnr_at_least gl_sky_cube_ll.exr tr_sky_cube.exr 35
# The modes differ from each other (the comparison could not pass by
# drawing the same thing every time).
oiiotool tr_modulate.exr tr_blend.exr --diff >/dev/null 2>&1 && fail "modulate and blend are the same image"
exit 0
