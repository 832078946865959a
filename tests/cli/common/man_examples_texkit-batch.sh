# Every EXAMPLES command of texkit-batch(1) runs and exits 0, on the
# manifest that its MANIFEST section shows (with inputs made here), on a
# one-node Slurm cluster.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
source "$TEXKIT_SRC/tests/cli/cluster/slurm.bash"
page=$TEXKIT_SRC/man/texkit-batch.1
# The example manifest: the .nf block of the MANIFEST section, as the reader sees it.
awk '/^\.SH /{p = ($2 == "MANIFEST")} p' "$page" | awk '/^\.nf/{nf = 1; next} /^\.fi/{nf = 0; next} nf' |
  sed -e 's/\\-/-/g' -e "s/\\\\(aq/'/g" >textures.batch
[ "$(grep -vc '^#' textures.batch)" -ge 3 ] || { cat textures.batch; fail "no manifest in MANIFEST"; }
mkdir in out
make_checker in/bricks.png 32
make_checker 'in/old bricks.png' 16
oiiotool --pattern noise:seed=1 32x32 1 -d uint8 -o in/rock_height.png
make_sky in/sky.exr 64
start_slurm 2
run_man_examples "$page"
for f in bricks.tx 'old bricks.tx' rock_normal.png sky_cube.exr; do [ -s "out/$f" ] || fail "the examples made no out/$f"; done
