# SIGINT or SIGTERM while mipgen writes (a temporary exists) ends it with
# status 128 + N, and leaves no partial asset and no temporary file behind.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise 2048x2048 4 -d float -o big.exr
for sig in INT TERM; do
  interrupt_while_writing $sig mipgen big.exr -o out.exr --mip-source level0 --filter lanczos3 --levels-out 'l_%d.exr'
  expect_no_file out.exr l_0.exr
done
