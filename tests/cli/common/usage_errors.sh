# Every usage error of every tool is one line in the house style,
# "TOOL: error: --option: what is wrong", with the nearest option or word
# suggested, exit 2, and nothing left behind: the cases of issue 11, then a
# sweep of every tool (an unknown option, a misspelt word, a missing value,
# a bad number).
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
small_inputs
UNWANTED_OUTPUTS="out.tx out.png out.exr"

# The cases of the issue.
usage_says spheremap "spheremap: error: --size: '512x512' is not a whole number (it takes one, e.g. --size 512)" \
  sky.exr -o out.exr --size 512x512
usage_says mipgen "mipgen: error: --wrp: unknown option (did you mean --wrap?)" in.png -o out.tx --wrp periodic
usage_says mipgen "mipgen: error: --tile: needs 2 whole numbers, got 1" in.png -o out.tx --tile 64
usage_says mipgen "mipgen: error: --tile: needs 2 whole numbers, got 1" in.png --tile 64 -o out.tx
usage_says mipgen "mipgen: error: --wrap: 'periodic,clamp' is two modes; give one for both axes, or one for each with --swrap periodic --twrap clamp" \
  in.png -o out.tx --wrap periodic,clamp
usage_says bumpnormal "--swrap periodic --twrap mirror" in.png -o out.png --wrap periodic,mirror
# --colorspace names the spaces of the config: the built-in one, $OCIO, --colorconfig.
usage_says mipgen "mipgen: error: --colorspace: 'sRBG' is not a colour space of the OCIO config (built-in), which has linear, sRGB, Rec709, Gamma2.2, raw (did you mean 'sRGB'?)" \
  in.png -o out.tx --colorspace sRBG
usage_says spheremap "--out-colorspace: 'Rec790' is not a colour space" sky.exr -o out.exr --out-colorspace Rec790
grep -qF "(did you mean 'Rec709'?)" err.txt || { cat err.txt; fail "a transposed colour space is not suggested"; }
make_two_space_config two.ocio
usage_says mipgen "which has scene_lin, plain (did you mean 'scene_lin'?)" in.png -o out.tx --colorconfig two.ocio --colorspace scene_lni
OCIO=two.ocio usage_says cubemap2sphere "two.ocio), which has scene_lin, plain" cube.exr -o out.exr --colorspace sRGB
# Other messages of the same kind.
usage_says mipgen "mipgen: error: b.png: unexpected argument (mipgen takes one INPUT)" in.png b.png -o out.tx
usage_says mipgen "mipgen: error: clamp: unexpected argument after '--wrap periodic' (--wrap takes one value)" \
  in.png -o out.tx --wrap periodic clamp
usage_says mipgen "mipgen: error: -output: unknown option (did you mean --output?)" -output out.tx in.png
usage_says mipgen "mipgen: error: --Filter: unknown option (did you mean --filter?)" in.png -o out.tx --Filter box
usage_says mipgen "mipgen: error: -x: unknown option (see 'mipgen --help')" in.png -o out.tx -x
usage_says mipgen "mipgen: error: --output: missing (see 'mipgen --help')" in.png
usage_says mipgen "mipgen: error: INPUT: missing (see 'mipgen --help')" -o out.tx
usage_says mipgen "mipgen: error: --output: needs a value" in.png -o
usage_says mipgen "mipgen: error: --data: is a switch and takes no value" in.png -o out.tx --data=maybe
usage_says mipgen "mipgen: error: --threads: must be between 0 and 1024, not 5000" in.png -o out.tx --threads 5000
usage_says mipgen "mipgen: error: --colorconfig: 'none.ocio' does not exist" in.png -o out.tx --colorconfig none.ocio
usage_says mipgen "mipgen: error: --compression: 'zpi' is not one of none, zip, lzw, packbits, rle, zips, piz, pxr24, b44, b44a, dwaa, dwab (did you mean 'zip'?)" \
  in.png -o out.tx --compression zpi
usage_says bumpnormal "bumpnormal: error: --procedural: 'fbn' is not one of perlin, fbm, turbulence, marble, wood, sine (did you mean 'fbm'?)" \
  --procedural fbn:freq=8 --size 8x8 -o out.png
usage_says shadowbake "shadowbake: error: --light: missing (see 'shadowbake --help')" scene.json -o out.exr
usage_says texrender "texrender: error: --completion: 'bsh' is not one of bash (did you mean 'bash'?)" --completion bsh

# The sweep: for each tool an unknown option, a misspelt word, a missing
# value and a bad number, each after arguments that work on their own.
sweep() {
  local tool=$1; shift
  # shellcheck disable=SC2046
  set -- $(base_args "$tool")
  expect_exit 0 "$tool" "$@" -q
  rm -f out.tx out.png out.exr
  case $tool in
    mipgen) u=(--filtr box "--filtr: unknown option (did you mean --filter?)")
            w=(--filter lanczso "--filter: 'lanczso' is not one of box, triangle, gaussian, mitchell, catmull-rom, lanczos3, kaiser (did you mean 'lanczos3'?)")
            m=(--fixnan "--fixnan: needs one of none, black, box3")
            n=(--max-gib lots "--max-gib: 'lots' is not a number") ;;
    bumpnormal) u=(--kernal sobel "--kernal: unknown option (did you mean --kernel?)")
            w=(--kind slope "--kind: 'slope' is not one of normal, slopes, height (did you mean 'slopes'?)")
            m=(--scale "--scale: needs a number")
            n=(--scale 1,5 "--scale: '1,5' is not a number") ;;
    spheremap) u=(--layot cube "--layot: unknown option (did you mean --layout?)")
            w=(--layout cueb "--layout: 'cueb' is not one of sphere, latlong, cube (did you mean 'cube'?)")
            m=(--samples "--samples: needs a whole number")
            n=(--samples 2.5 "--samples: '2.5' is not a whole number") ;;
    cubemap2sphere) u=(--sise 8 "--sise: unknown option (did you mean --size?)")
            w=(--input-layout hcros "--input-layout: 'hcros' is not one of cube, hcross, vcross (did you mean 'hcross'?)")
            m=(--view "--view: needs a value")
            n=(--samples many "--samples: 'many' is not a whole number") ;;
    shadowbake) u=(--softnes 2 "--softnes: unknown option (did you mean --softness?)")
            w=(--kind moment "--kind: 'moment' is not one of depth, moments (did you mean 'moments'?)")
            m=(--bias "--bias: needs a number")
            n=(--bias big "--bias: 'big' is not a number") ;;
    texrender) u=(--samplng nearest "--samplng: unknown option (did you mean --sampling?)")
            w=(--sampling trilnear "--sampling: 'trilnear' is not one of nearest, bilinear, trilinear, anisotropic, ewa (did you mean 'trilinear'?)")
            m=(--aov "--aov: needs one of beauty, depth, normal, uv, miplevel")
            n=(--size 2.5 "--size: '2.5' is not a whole number") ;;
  esac
  usage_says "$tool" "$tool: error: ${u[2]}" "$@" "${u[0]}" "${u[1]}"
  usage_says "$tool" "$tool: error: ${w[2]}" "$@" "${w[0]}" "${w[1]}"
  usage_says "$tool" "$tool: error: ${m[1]}" "$@" "${m[0]}"
  usage_says "$tool" "$tool: error: ${n[2]}" "$@" "${n[0]}" "${n[1]}"
  # And every word option of every tool refuses a word it does not take.
  usage_says "$tool" "$tool: error: --datatype: 'int8' is not one of uint8, uint16, half, float (did you mean 'uint8'?)" "$@" -d int8
  usage_says "$tool" "$tool: error: --threads: 'all' is not a whole number" "$@" --threads all
}
for tool in $TEXKIT_TOOLS; do sweep "$tool"; done
echo "usage errors: all in the house style"
