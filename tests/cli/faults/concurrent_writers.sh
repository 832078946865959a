# Two processes write the same output a hundred times each, at once, from
# two inputs: every run succeeds (their temporaries never collide: PID and
# counter, created O_EXCL), and after every run the output is one complete
# file, a's or b's (rename is atomic). Tiny images, so the runs overlap often.
source "$TEXKIT_CLI_LIB"
make_checker a.png 16
oiiotool --pattern noise:seed=3 16x16 3 -d uint8 -o b.png
mipgen a.png -o a.tx && mv a.tx a.ref
mipgen b.png -o b.tx && mv b.tx b.ref
cmp -s a.ref b.ref && fail "the two inputs bake the same bytes"
writer() {  # writer INPUT: 100 runs, each checked
  local i
  for i in $(seq 100); do
    mipgen "$1" -o out.tx 2>>"err_$1.txt" || { echo "run $i of $1 failed: $(cat "err_$1.txt")"; return 1; }
    # One read of out.tx (the other writer may replace it between two):
    # cat reads the one file it opened; cp (coreutils 9) fails when the name
    # is renamed over while it copies.
    cat out.tx >"snap_$1"
    cmp -s "snap_$1" a.ref || cmp -s "snap_$1" b.ref || { echo "after run $i of $1, out.tx is neither a's nor b's"; return 1; }
  done
}
writer a.png >log_a.txt &
pa=$!
writer b.png >log_b.txt &
pb=$!
ra=0; wait $pa || ra=$?
rb=0; wait $pb || rb=$?
[ "$ra" -eq 0 ] || fail "writer a: $(cat log_a.txt)"
[ "$rb" -eq 0 ] || fail "writer b: $(cat log_b.txt)"
cmp -s out.tx a.ref || cmp -s out.tx b.ref || fail "out.tx is neither a's nor b's at the end"
expect_no_temporaries
