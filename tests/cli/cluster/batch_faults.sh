# texkit-batch when tasks are cancelled: 30 mipgen jobs of 1024x1024 PNGs,
# two at a time, submitted without waiting. Once three are done, one task is
# cancelled while it writes its output, and two that wait; later the whole
# job. The report lists them as not run (exit 1); every output that exists is
# whole, the bytes of a local run; no temporary is left; a re-submit
# completes everything, byte for byte.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/cluster/slurm.bash"
source "$TEXKIT_SRC/tests/cli/cluster/batch.bash"
start_slurm 2

mkdir -p jobs/in jobs/out
for i in $(seq 30); do
  oiiotool --pattern noise:type=uniform:seed=$i 1024x1024 3 -d uint8 -o jobs/in/n$i.png
  echo "mipgen in/n$i.png -o out/n$i.tx --filter lanczos3 --mip-source level0"
done >jobs/n.batch
logs=jobs/.texkit-batch/n.batch

start=$(date +%s.%N)
expect_exit 0 texkit-batch run jobs/n.batch --jobs 2
echo "run: 30 tasks, 2 at a time, in $(seconds_since "$start") s"
mv jobs/out local && mkdir jobs/out

# done_count: how many tasks have ended with status 0.
done_count() { grep -lx 0 "$logs"/task-*.status 2>/dev/null | wc -l; }
# wait_done N: until N tasks are done (at most 300 s).
wait_done() {
  local i
  for ((i = 0; i < 3000; i++)); do [ "$(done_count)" -ge "$1" ] && return 0; sleep 0.1; done
  fail "fewer than $1 tasks done after 300 s: $(squeue -h -r)"
}
# cancel_while_writing JOB: scancels a running task of JOB while its output's
# temporary exists and holds less than a quarter of the file (so mid-write,
# not about to be renamed); prints the task's number.
cancel_while_writing() {
  local i t
  for ((i = 0; i < 3000; i++)); do
    for t in $(squeue -h -r -j "$1" -t R -o %i | sed 's/.*_//'); do
      if [ -n "$(find jobs/out -name ".n$t.tx.tmp-*" -size -1000k)" ]; then scancel "$1_$t"; echo "$t"; return 0; fi
    done
    sleep 0.01
  done
  fail "no task of job $1 was seen writing within 30 s"
}

expect_exit 0 texkit-batch submit jobs/n.batch --no-wait --max-running 2 --cpus 1
job=$(cat out.txt)
[ "$job" = "$(cat "$logs/job")" ] || fail "--no-wait printed '$job', the log dir names job $(cat "$logs/job")"
# While it runs: the report says so, and a second submission is refused.
expect_exit 1 texkit-batch report jobs/n.batch
report_says "not run yet (job $job is still queued or running)"
expect_exit 2 texkit-batch submit jobs/n.batch
expect_one_line_error texkit-batch "job $job of this manifest is still queued or running"

wait_done 3
# Two that wait, but not the next two: those start at once when a slot
# frees, and a task cancelled while Slurm launches it may still run to the
# end (then it is done, rightly, but tests nothing).
waiting=$(squeue -h -r -j "$job" -t PD -o %i | sed 's/.*_//' | sort -n | sed -n 3,4p)
[ "$(wc -w <<<"$waiting")" -eq 2 ] || fail "not four tasks pending: $(squeue -h -r)"
for t in $waiting; do scancel "${job}_$t"; done
writing=$(cancel_while_writing "$job")
echo "cancelled task $writing while it wrote, and tasks" $waiting "before they ran"
# The tasks after them still run; then the whole job is cancelled.
wait_done $(($(done_count) + 3))
scancel "$job"
for ((i = 0; i < 600; i++)); do [ -z "$(squeue -h -j "$job")" ] && break; sleep 0.1; done
[ -z "$(squeue -h -j "$job")" ] || fail "job $job still in squeue 60 s after scancel: $(squeue -h -r)"

expect_exit 1 texkit-batch report jobs/n.batch
for t in $waiting; do
  report_says "task $t (out/n$t.tx): cancelled / no status (scancel, or its node failed): re-submit"
done
# The one that was writing: no status, or the signal's (if its shell lived on).
grep -qE "^texkit-batch: task $writing \(out/n$writing.tx\): (cancelled / no status|killed by SIGTERM).*: re-submit$" err.txt ||
  { cat err.txt; fail "task $writing, cancelled while it wrote, is not reported as not run"; }
# Their outputs are not there. (Should the one that was writing have
# finished between the look and the signal, its output is whole: below.)
for t in $waiting; do expect_no_file "jobs/out/n$t.tx"; done
[ ! -e "jobs/out/n$writing.tx" ] || echo "task $writing ended before the signal came"
done=$(done_count)
report_says "$done of 30 done, 0 failed, $((30 - done)) not run"
[ "$done" -lt 27 ] || fail "the whole-job scancel left nothing to cancel ($done done)"
# No partial output: what is there reads whole and is the local run's.
for f in jobs/out/*.tx; do
  iinfo "$f" >/dev/null || fail "$f does not read"
  same_bytes "$f" "local/${f#jobs/out/}"
done
expect_no_temporaries jobs
echo "$done of 30 done when cancelled; their outputs whole"

start=$(date +%s.%N)
expect_exit 0 texkit-batch submit jobs/n.batch --max-running 2
echo "re-submit: $((30 - done)) tasks to do, $done up to date, in $(seconds_since "$start") s"
report_says "30 of 30 done, 0 failed, 0 not run"
for i in $(seq 30); do same_bytes "jobs/out/n$i.tx" "local/n$i.tx"; done
expect_no_temporaries jobs
echo "batch_faults: cancelled tasks reported, no partial output, re-submit completes"
