# Small golden textures, compared with idiff thresholds. After a deliberate
# change: TEXKIT_UPDATE_GOLDENS=1 ctest -R golden, then review and commit.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern fill:topleft=0.9,0.1,0.1,1:topright=0.1,0.9,0.1,1:bottomleft=0.1,0.1,0.9,0.5:bottomright=1,1,1,1 48x40 4 \
  --pattern noise:type=gaussian:mean=0:stddev=0.1:seed=1 48x40 4 --add -d uint8 -o src.png
mipgen src.png -o default.tx
golden_ok default.tx mipgen/default.tx -a -fail 0.004
mipgen src.png -o kaiser_periodic.exr --filter kaiser --wrap periodic --mip-source level0
golden_ok kaiser_periodic.exr mipgen/kaiser_periodic.exr -a -fail 0.002 -warn 0.001
mipgen src.png -o lanczos_mirror16.tx --filter lanczos3 --wrap mirror -d uint16 --resize up
golden_ok lanczos_mirror16.tx mipgen/lanczos_mirror16.tx -a -fail 0.002 -warn 0.001
