# SIGINT or SIGTERM in the middle of the work leaves no partial asset and no
# temporary file behind.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise 4096x4096 4 -d float -o big.exr
for sig in INT TERM; do
  mipgen big.exr -o out.exr --mip-source level0 --filter lanczos3 --levels-out 'l_%d.exr' &
  pid=$!
  # Wait until it has started writing, or give it a moment.
  for _ in $(seq 50); do
    [ -n "$(find . -name '.*.tmp-*' | head -1)" ] && break
    sleep 0.05
  done
  kill -$sig $pid
  set +e; wait $pid; rc=$?; set -e
  [ "$rc" -ne 0 ] || fail "SIG$sig: mipgen finished before the signal; make the input larger"
  expect_no_file out.exr l_0.exr
  expect_no_temporaries
done
