# A SIGKILL leaves ".NAME.tmp-PID-N" beside the output; the next run that
# writes NAME sweeps away such temporaries of a PID that is no live process
# and whose lock no one holds, and nothing else: not a live writer's, not one
# whose dead PID's file is still locked (a reused PID), not another output's.
source "$TEXKIT_CLI_LIB"
make_checker src.png 64
# A PID that is no live process: a child that has ended.
sh -c 'exit 0' &
dead=$!
wait $dead
kill -0 $dead 2>/dev/null && fail "PID $dead is still alive"
touch ".out.tx.tmp-$dead-0" ".out.tx.tmp-$dead-7"        # stale: swept
touch ".out.tx.tmp-$$-0"                                  # this shell's: alive, kept
touch ".other.tx.tmp-$dead-0"                             # another output's: kept
touch ".out.tx.tmp-$dead-1x" ".out.tx.tmp-$dead-" "out.tx.tmp-$dead-3"  # not temporaries' names: kept
touch ".out.tx.tmp-$dead-2"                               # dead PID, but locked: kept
# (The subshell takes the lock and becomes the sleep, so killing it lets go.)
(exec 9<".out.tx.tmp-$dead-2" && flock 9 && exec sleep 30) >/dev/null 2>&1 &
holder=$!
for _ in $(seq 100); do   # until flock holds the lock
  flock -n ".out.tx.tmp-$dead-2" true || break
  sleep 0.05
done
flock -n ".out.tx.tmp-$dead-2" true && fail "flock(1) never took the lock"
mkdir sub
touch "sub/.out.tx.tmp-$dead-0"                           # another folder: kept
mipgen src.png -o out.tx
expect_no_file ".out.tx.tmp-$dead-0" ".out.tx.tmp-$dead-7"
for f in ".out.tx.tmp-$$-0" ".other.tx.tmp-$dead-0" ".out.tx.tmp-$dead-1x" ".out.tx.tmp-$dead-" \
  "out.tx.tmp-$dead-3" ".out.tx.tmp-$dead-2" "sub/.out.tx.tmp-$dead-0"; do
  [ -e "$f" ] || fail "'$f' was swept away but is not a stale temporary of out.tx"
done
kill $holder
wait $holder || true
# Unlocked now: the next run sweeps it.
mipgen src.png -o out.tx
expect_no_file ".out.tx.tmp-$dead-2"
rm -f ".out.tx.tmp-$$-0" ".other.tx.tmp-$dead-0" ".out.tx.tmp-$dead-1x" ".out.tx.tmp-$dead-" "out.tx.tmp-$dead-3" "sub/.out.tx.tmp-$dead-0"
# A temporary that a SIGKILL left: swept by the next run, which succeeds.
oiiotool --pattern noise 1024x1024 4 -d float -o big.exr
mipgen big.exr -o big.tx --filter lanczos3 &
pid=$!
wait_for_temporary $pid
kill -KILL $pid
wait $pid || true
left=$(compgen -G '.big.tx.tmp-*') || fail "the SIGKILL left no temporary: nothing to sweep"
mipgen src.png -o big.tx
[ ! -e "$left" ] || fail "'$left', left by a SIGKILL, was not swept"
iinfo big.tx >/dev/null || fail "big.tx does not read"
expect_no_temporaries
