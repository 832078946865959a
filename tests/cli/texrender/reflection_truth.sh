# texrender's mirror-sphere reflections against the supersampled truth
# (tests/reference/reflection_truth.h: 16 x 16 exact reflection rays a pixel,
# each looked up bilinearly in level 0 of the same map through the GL
# reference's own mappings, plain_environment.h: GL_SPHERE_MAP's s and t,
# OpenEXR's CubeMap; neither texkit's EnvironmentMap nor its Camera), beside
# llvmpipe's (GL_SPHERE_MAP, GL_REFLECTION_MAP through
# tests/reference/glref.cpp), over the disc (the pixels wholly inside the
# silhouette) and over its rim band (the outer 10% of the radius), for a
# sphere map and for a cube map of a soft checker environment made with
# spheremap:
#   - texrender's RMS error is at most llvmpipe's;
#   - and at most an absolute bound. Measured (this scene, 200 x 200):
#                     disc      rim
#       sphere map    0.00613   0.00928   (llvmpipe 0.01208, 0.02169)
#       cube map      0.00750   0.01094   (llvmpipe 0.02293, 0.04112)
#     the bounds are these with half again as margin, rounded up: sphere
#     0.0092 and 0.0140, cube 0.0113 and 0.0165. (llvmpipe's figures alone
#     let texrender drift to twice its error, three times on the cube map's
#     rim: a texrender 2% too bright, 0.012 from the truth, passed them.)
# (tests/unit/test_shading.cpp holds texrender to llvmpipe's figures on an
# environment of its own, without OpenGL.)
source "$TEXKIT_CLI_LIB"
glref=${TEXKIT_GLREF:?}
truth=$(dirname "$glref")/texkit_reflection_truth  # built beside it
[ -x "$truth" ] || fail "no $truth"
# A 32 x 16 checker in latitude and longitude, softened, in [0, 1] (GL's
# 8-bit textures clamp).
oiiotool --pattern checker:width=32:height=32:color1=0.9,0.65,0.2:color2=0.1,0.25,0.5 1024x512 3 \
  --blur 9x9 -d float -o checker.exr
spheremap checker.exr -o env_sphere.exr --size 256
spheremap checker.exr -o env_cube.exr --layout cube --size 128
# The absolute bounds on texrender's RMS error: disc, rim.
declare -A max_disc=([env_sphere]=0.0092 [env_cube]=0.0113) max_rim=([env_sphere]=0.0140 [env_cube]=0.0165)
for env in env_sphere env_cube; do
  mirror_sphere_scene "mirror_$env.json" "$env.exr" 128
  "$glref" "mirror_$env.json" "gl_$env.exr" || fail "glref $env"
  texrender "mirror_$env.json" -o "tr_$env.exr" -d float
  "$truth" "mirror_$env.json" "truth_$env.exr" "tr_$env.exr" "gl_$env.exr" >"rms_$env.txt" ||
    fail "texkit_reflection_truth $env"
  cat "rms_$env.txt"
  # IMAGE disc_rms D rim_rms R disc_pixels N rim_pixels M
  read -r _ _ tr_disc _ tr_rim _ disc_pixels _ rim_pixels < <(grep "^tr_" "rms_$env.txt")
  read -r _ _ gl_disc _ gl_rim _ _ _ _ < <(grep "^gl_" "rms_$env.txt")
  [ "$disc_pixels" -gt 20000 ] && [ "$rim_pixels" -gt 1000 ] ||
    fail "$env: only $disc_pixels disc and $rim_pixels rim pixels"
  awk -v t="$tr_disc" -v g="$gl_disc" 'BEGIN {exit !(t <= g)}' ||
    fail "$env: texrender's disc RMS $tr_disc is above llvmpipe's $gl_disc"
  awk -v t="$tr_rim" -v g="$gl_rim" 'BEGIN {exit !(t <= g)}' ||
    fail "$env: texrender's rim RMS $tr_rim is above llvmpipe's $gl_rim"
  awk -v t="$tr_disc" -v m="${max_disc[$env]}" 'BEGIN {exit !(t <= m)}' ||
    fail "$env: texrender's disc RMS $tr_disc is above the bound ${max_disc[$env]}"
  awk -v t="$tr_rim" -v m="${max_rim[$env]}" 'BEGIN {exit !(t <= m)}' ||
    fail "$env: texrender's rim RMS $tr_rim is above the bound ${max_rim[$env]}"
  # The truth is not texrender's own image: the comparison could fail.
  awk -v t="$tr_disc" 'BEGIN {exit !(t > 0)}' || fail "$env: texrender's image is the truth"
done
# --sampling ewa (issue 26): each cell of the pixel's reflection an
# elliptical lookup of its own footprint (on a cube map, where it stays
# inside a face), nearer the truth than the default on the disc and on the
# rim. Measured: sphere map 0.00552 and 0.00863 against 0.00613 and 0.00928,
# cube map 0.00635 and 0.01075 against 0.00750 and 0.01094.
for env in env_sphere env_cube; do
  texrender "mirror_$env.json" -o "ewa_$env.exr" -d float --sampling ewa
  "$truth" "mirror_$env.json" "truth_ewa_$env.exr" "ewa_$env.exr" "tr_$env.exr" >"rms_ewa_$env.txt" ||
    fail "texkit_reflection_truth ewa $env"
  cat "rms_ewa_$env.txt"
  read -r _ _ ewa_disc _ ewa_rim _ _ _ _ < <(grep "^ewa_" "rms_ewa_$env.txt")
  read -r _ _ tr_disc _ tr_rim _ _ _ _ < <(grep "^tr_" "rms_ewa_$env.txt")
  awk -v e="$ewa_disc" -v t="$tr_disc" -v er="$ewa_rim" -v tr="$tr_rim" 'BEGIN {exit !(e < t && er < tr)}' ||
    fail "$env: EWA's reflections ($ewa_disc disc, $ewa_rim rim) are not nearer the truth than the default's ($tr_disc, $tr_rim)"
done
exit 0
