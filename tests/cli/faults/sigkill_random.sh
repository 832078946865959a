# SIGKILL at random moments of a bake, 50 times: the output path holds the
# complete file of an earlier run every time (a or b: the runs alternate
# between two inputs), never a partial one; each kill leaves at most one
# temporary (the next run sweeps the one before), and a finished run leaves
# none.
source "$TEXKIT_CLI_LIB"
# (2048²: with the start-up gone a 1024² bake is over in about 0.2 s.)
oiiotool --pattern noise:seed=1 2048x2048 4 -d half -o a.exr
oiiotool --pattern noise:seed=2 2048x2048 4 -d half -o b.exr
bake() { mipgen "$1" -o out.exr --filter lanczos3 -d half; }
start=$(date +%s%N)
bake a.exr
ms=$((($(date +%s%N) - start) / 1000000))
cp out.exr a.ref
bake b.exr
cp out.exr b.ref
cmp -s a.ref b.ref && fail "the two inputs bake the same bytes"
echo "one bake: $ms ms"
[ "$ms" -ge 200 ] || fail "a bake takes $ms ms: too short to be killed at random moments"
RANDOM=12  # the same moments every run
killed_writing=0
for i in $(seq 50); do
  src=a.exr; [ $((i % 2)) -eq 0 ] && src=b.exr
  delay=$((RANDOM % (ms * 11 / 10 + 1)))
  # (mipgen itself in the background, not the function: $! must be mipgen's
  # PID, or the kill would end a subshell and leave mipgen running.)
  mipgen $src -o out.exr --filter lanczos3 -d half 2>/dev/null &
  pid=$!
  sleep "$(awk -v d="$delay" 'BEGIN {printf "%.3f", d / 1000}')"
  compgen -G '.out.exr.tmp-*' >/dev/null && killed_writing=$((killed_writing + 1))
  kill -KILL $pid 2>/dev/null || true
  wait $pid 2>/dev/null || true
  [ -e out.exr ] || fail "kill $i (after $delay ms): out.exr is gone"
  cmp -s out.exr a.ref || cmp -s out.exr b.ref || fail "kill $i (after $delay ms): out.exr is not a complete earlier file"
  n=$(find . -maxdepth 1 -name '.out.exr.tmp-*' | wc -l)
  [ "$n" -le 1 ] || fail "kill $i: $n temporaries left (the runs do not sweep)"
done
echo "$killed_writing of 50 kills came while a temporary existed"
[ "$killed_writing" -ge 5 ] || fail "only $killed_writing kills came while writing: the delays miss the write"
bake a.exr
same_bytes out.exr a.ref
iinfo -a out.exr >/dev/null || fail "out.exr does not read"
expect_no_temporaries
