# --resize up|down|nearest resamples to a power of two first.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:seed=2 640x480 3 -d uint8 -o in.png
mipgen in.png -o up.tx --resize up
iinfo up.tx | grep -q "1024 x  512" || { iinfo up.tx; fail "up"; }
mipgen in.png -o down.tx --resize down
iinfo down.tx | grep -q "512 x  256" || { iinfo down.tx; fail "down"; }
mipgen in.png -o near.tx --resize nearest
iinfo near.tx | grep -q "512 x  512" || { iinfo near.tx; fail "nearest"; }
mipgen in.png -o none.tx
iinfo none.tx | grep -q "640 x  480" || { iinfo none.tx; fail "none"; }
