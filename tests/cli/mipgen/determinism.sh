# The same bytes for the same input and options, whatever --threads is.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:seed=9 333x211 4 -d uint8 -o in.png
for out in a.tx a.exr; do
  for filter in box lanczos3; do
    mipgen in.png -o t1_$out --threads 1 --filter $filter --mip-source level0
    mipgen in.png -o t2_$out --threads 2 --filter $filter --mip-source level0
    mipgen in.png -o t0_$out --filter $filter --mip-source level0
    same_bytes t1_$out t2_$out
    same_bytes t1_$out t0_$out
  done
done
