# The side of an area light's maps (issue 21, item 6: a 2048^2 bake of 64
# samples took 5.6 s on maps of 2048, over its goal of 5 s): 2048 up to 16
# light samples, 2048 sqrt(16 / N) past them (at least 256), --map-size
# when given; texkit:options records the side the maps had, and the memory
# check counts every point's map.
source "$TEXKIT_CLI_LIB"
cat >scene.json <<'JSON'
{"lights": [{"name": "key", "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cone": 40}],
 "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4]},
             {"name": "box", "type": "cube", "translate": [0, 0.6, 0], "scale": [0.8, 0.8, 0.8]}]}
JSON
# side_is WANT ARGS...: a bake of ARGS records map=WANT.
side_is() {
  local want=$1; shift
  expect_exit 0 shadowbake scene.json --light key --bake-object floor -o floor.exr --size 8 "$@"
  iinfo -v floor.exr | grep -q "texkit:options: .* map=$want " ||
    { iinfo -v floor.exr | grep options; fail "'$*': the maps are not $want a side"; }
}
side_is 2048
side_is 2048 --light-radius 0.2
side_is 2048 --light-radius 0.2 --light-samples 16
side_is 1024 --light-radius 0.2 --light-samples 64
side_is 512 --light-radius 0.2 --light-samples 256
side_is 256 --light-radius 0.2 --light-samples 1024
side_is 2048 --light-radius 0.2 --light-samples 64 --map-size 2048
side_is 64 --light-radius 0.2 --light-samples 64 --map-size 64
# 64 maps of 2048^2 are 2 GiB of depths and moments: over --max-gib 1 now,
# which the check of one map's 32 MiB let through.
expect_usage_error shadowbake scene.json --light key --bake-object floor -o floor.exr --size 8 \
  --light-radius 0.2 --light-samples 64 --map-size 2048 --max-gib 1
grep -qF "over --max-gib" err.txt || { cat err.txt; fail "the maps' memory is not checked"; }
echo "map_side: the maps of an area light hold as many texels as 16 of 2048^2"
