# texkit-batch report, without a cluster: after a run, each task is done,
# failed (with the tool's error), or not run (no status, or a signal's); the
# manifest's changes since are noticed; a new run clears the last one's task
# files but never an output.
source "$TEXKIT_CLI_LIB"
mkdir in out
for i in 1 2 3 4; do make_checker in/c$i.png 8; done
printf 'mipgen in/c%d.png -o out/c%d.tx\n' 1 1 2 2 3 3 4 4 >m.batch
echo 'mipgen in/none.png -o out/none.tx' >>m.batch
logs=.texkit-batch/m.batch
expect_exit 1 texkit-batch run m.batch --jobs 2
grep -qx "texkit-batch: task 5 (out/none.tx): mipgen: error: in/none.png: cannot open: No such file or directory" err.txt ||
  { cat err.txt; fail "the failed task is not reported with mipgen's error"; }
grep -qx "texkit-batch: 4 of 5 done, 1 failed, 0 not run" err.txt || { cat err.txt; fail "wrong summary"; }
# What a cancelled or killed task leaves: no status, or a signal's.
rm "$logs/task-2.status"
echo 143 >"$logs/task-3.status"
expect_exit 1 texkit-batch report m.batch
grep -qx "texkit-batch: task 2 (out/c2.tx): no status (the run was interrupted): run again" err.txt || { cat err.txt; fail "task 2"; }
grep -qx "texkit-batch: task 3 (out/c3.tx): killed by SIGTERM: run again" err.txt || { cat err.txt; fail "task 3"; }
grep -qx "texkit-batch: 2 of 5 done, 1 failed, 2 not run" err.txt || { cat err.txt; fail "wrong summary"; }
[ "$(wc -l <err.txt)" -eq 4 ] || { cat err.txt; fail "the report is not four lines"; }
echo '# a comment' >>m.batch
expect_exit 1 texkit-batch report m.batch
grep -q "warning: m.batch has changed since it was submitted" err.txt || { cat err.txt; fail "no warning of the change"; }
# A new run: the last one's task files are gone (the stale .err of the
# failed task too), the outputs stay (and are up to date).
make_checker in/none.png 8
touch "$logs/.task-9.status.tmp-1"
ls -i out/c1.tx >inode.txt
expect_exit 0 texkit-batch run m.batch -v
grep -qx "texkit-batch: 5 of 5 done, 0 failed, 0 not run" err.txt || { cat err.txt; fail "wrong summary"; }
ls -i out/c1.tx | diff inode.txt - || fail "out/c1.tx was rewritten, not found up to date"
grep -q "up to date" "$logs/task-1.err" || fail "task 1: $(cat "$logs/task-1.err")"
grep -q "error" "$logs/task-5.err" && fail "task 5's .err holds the last run's error"
expect_no_temporaries
# --log-dir: anywhere, and report finds it there only.
expect_exit 0 texkit-batch run m.batch --log-dir elsewhere
[ -f elsewhere/task-5.status ] || fail "--log-dir: no elsewhere/task-5.status"
expect_exit 0 texkit-batch report m.batch --log-dir=elsewhere
echo "report: done, failed, not run; a new run clears the task files"
