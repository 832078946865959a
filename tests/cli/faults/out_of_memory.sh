# Under `ulimit -v` below what a bake needs, a tool ends with the one-line
# out-of-memory error and exit 1, not a crash or a signal, and leaves
# nothing; also when the allocation that fails is on a worker thread (the
# parallel loops, the decoding thread). The limit is measured: the least
# address space in which a tiny bake succeeds, plus 256 MiB, far below the
# GiBs that the large bakes need. (Below about 450 MiB the process cannot
# even start: shared libraries fail to map, or a library's static
# initialiser (log4cplus, through OpenImageIO's plugins) aborts on a thread
# it cannot create, before main; nothing of texkit's runs then.)
source "$TEXKIT_CLI_LIB"
make_checker tiny.png 16
runs_within() {  # runs_within KIB: a tiny bake succeeds under ulimit -v KIB
  (ulimit -v "$1" && exec mipgen tiny.png -o tiny.tx) >/dev/null 2>&1
}
lo=1024 hi=$((4 * 1024 * 1024))
runs_within $hi || fail "a tiny bake fails even within 4 GiB of address space"
while [ $((hi - lo)) -gt 8192 ]; do
  mid=$(((lo + hi) / 2))
  if runs_within $mid; then hi=$mid; else lo=$mid; fi
done
limit=$((hi + 256 * 1024))
echo "a tiny bake needs $((hi / 1024)) MiB of address space; the limit is $((limit / 1024)) MiB"
limited() { (ulimit -v $limit && exec "$@"); }
oiiotool --pattern checker:width=64:height=64 8192x8192 3 -d uint8 -o big.png
oiiotool --pattern checker:width=64:height=64 8192x4096 3 -d uint8 -o sky.png
expect_oom() {  # expect_oom TOOL ARGS...: exit 1 and the one-line error
  expect_exit 1 limited "$@"
  expect_one_line_error "$1" "out of memory"
}
# (mipgen streams a plain bake in bounded memory; filtering every level from
# level 0 holds level 0 whole, 768 MiB of floats.)
expect_oom mipgen big.png -o big.tx --mip-source level0
expect_oom bumpnormal --procedural fbm --size 16384x16384 -o n.exr
expect_oom spheremap sky.png -o s.exr --input-layout latlong --size 8192
expect_no_file big.tx n.exr s.exr
expect_no_temporaries
