# texkit-batch on a one-node Slurm cluster: a manifest of 13 jobs (eleven
# mipgen, a bumpnormal, a spheremap; one with a missing input) run here
# (texkit-batch run) and as one job array (submit) gives the same bytes; the
# failed line is reported with the tool's error, exit 1; with the input made,
# a re-submit redoes only that task (the others are up to date, their files
# untouched), exit 0; with --lines-per-task, fewer array tasks run the same
# lines. Every bad manifest is refused before anything is submitted.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/cluster/slurm.bash"
source "$TEXKIT_SRC/tests/cli/cluster/batch.bash"
start_slurm 2

mkdir -p jobs/in jobs/out
for i in 1 2 3 4 5 6 7 8 9; do
  oiiotool --pattern checker:width=$i:height=$i 24x24 3 -d uint8 -o jobs/in/c$i.png
done
cp jobs/in/c1.png 'jobs/in/c 1.png'
make_sky jobs/in/sky.exr 32
cat >jobs/all.batch <<'EOF'
# Eleven textures, a normal map, a cube map; late.png is not made yet.
mipgen in/c1.png -o out/c1.tx --wrap periodic
mipgen in/c2.png -o out/c2.tx --filter box
mipgen in/c3.png -o out/c3.tx
mipgen in/c4.png -o out/c4.exr -d half
mipgen in/c5.png -o out/c5.tx --wrap clamp
mipgen in/c6.png -o out/c6.tx

mipgen in/c7.png -o out/c7.tx --filter lanczos3
mipgen in/c8.png --output=out/c8.tx
mipgen in/c9.png -oout/c9.tx
mipgen 'in/c 1.png' -o "out/c 1.tx"
bumpnormal in/c2.png -o out/normal.png
spheremap in/sky.exr --input-layout latlong -o out/cube.exr --layout cube --size 8
mipgen in/late.png -o out/late.tx
EOF
logs=jobs/.texkit-batch/all.batch
outputs=(c1.tx c2.tx c3.tx c4.exr c5.tx c6.tx c7.tx c8.tx c9.tx "c 1.tx" normal.png cube.exr)

# Here, without Slurm: every output but late.tx, and the report.
start=$(date +%s.%N)
expect_exit 1 texkit-batch run jobs/all.batch --jobs 2
echo "run: 13 tasks in $(seconds_since "$start") s"
report_says "task 13 (out/late.tx): mipgen: error: in/late.png: "
report_says "12 of 13 done, 1 failed, 0 not run"
[ "$(wc -l <err.txt)" -eq 2 ] || { cat err.txt; fail "run: the report is not two lines"; }
for f in "${outputs[@]}"; do [ -s "jobs/out/$f" ] || fail "run wrote no out/$f"; done
expect_no_file jobs/out/late.tx
mv jobs/out local && mkdir jobs/out

# The same as one job array: the same bytes, the same report.
start=$(date +%s.%N)
expect_exit 1 texkit-batch submit jobs/all.batch --cpus 1 --max-running 2
echo "submit (wait included): 13 tasks in $(seconds_since "$start") s"
report_says "task 13 (out/late.tx): mipgen: error: in/late.png: "
report_says "12 of 13 done, 1 failed, 0 not run"
job=$(cat "$logs/job")
array_tasks "$job" >tasks.txt
[ "$(wc -l <tasks.txt)" -eq 13 ] || { cat tasks.txt; fail "job $job is not an array of 13 tasks"; }
grep -q "NumCPUs=1 " tasks.txt || fail "job $job: not one CPU a task: $(head -1 tasks.txt)"
for f in "${outputs[@]}"; do same_bytes "jobs/out/$f" "local/$f"; done
expect_no_file jobs/out/late.tx
expect_exit 1 texkit-batch report jobs/all.batch
report_says "12 of 13 done, 1 failed, 0 not run"

# Made now, late.png's task alone does work: the others' files stay the same
# files (inodes), and their .err say "up to date".
for f in "${outputs[@]}"; do stat -c '%i %n' "jobs/out/$f"; done >inodes.txt
oiiotool --pattern checker:width=3:height=5 24x24 3 -d uint8 -o jobs/in/late.png
start=$(date +%s.%N)
expect_exit 0 texkit-batch submit jobs/all.batch -v --max-running 2
echo "re-submit (12 up to date, 1 to do): $(seconds_since "$start") s"
report_says "13 of 13 done, 0 failed, 0 not run"
for f in "${outputs[@]}"; do stat -c '%i %n' "jobs/out/$f"; done | diff inodes.txt - ||
  fail "the re-submit wrote outputs that were up to date"
for i in $(seq 12); do
  grep -q ": up to date$" "$logs/task-$i.err" || { cat "$logs/task-$i.err"; fail "task $i did not say 'up to date'"; }
done
grep -q "up to date" "$logs/task-13.err" && fail "task 13 says it was up to date"
grep -q "error" "$logs/task-13.err" && fail "task 13's .err still holds the first submission's error"
mipgen jobs/in/late.png -o late.tx
same_bytes jobs/out/late.tx late.tx
expect_exit 0 texkit-batch report jobs/all.batch
expect_no_temporaries

# --lines-per-task: 13 lines in 3 array tasks (5, 5, 3), each line still
# reported on its own; what was removed is made again, the same bytes.
rm "jobs/out/c3.tx" "jobs/out/cube.exr"
expect_exit 0 texkit-batch submit jobs/all.batch --lines-per-task 5 --max-running 2
report_says "13 of 13 done, 0 failed, 0 not run"
job=$(cat "$logs/job")
array_tasks "$job" >tasks.txt
[ "$(wc -l <tasks.txt)" -eq 3 ] || { cat tasks.txt; fail "--lines-per-task 5: job $job is not an array of 3 tasks"; }
for f in "${outputs[@]}"; do same_bytes "jobs/out/$f" "local/$f"; done
for i in $(seq 13); do [ -f "$logs/task-$i.status" ] || fail "--lines-per-task 5: line $i has no status"; done
expect_exit 2 texkit-batch submit jobs/all.batch --lines-per-task 0
expect_one_line_error texkit-batch "--lines-per-task"

# Refused, each with one line that names the manifest's line, and nothing
# submitted or cleared: the log dir of the last submission stays.
ls -l "$logs" >logs_before.txt
scontrol -o show job | wc -l >jobs_before.txt
refused() {  # refused LINE_NUMBER TEXT MANIFEST_LINE...
  local n=$1 text=$2; shift 2
  printf '%s\n' "$@" >jobs/bad.batch
  expect_exit 2 texkit-batch submit jobs/bad.batch
  expect_one_line_error texkit-batch "jobs/bad.batch:$n: "
  grep -qF -- "$text" err.txt || { cat err.txt; fail "the refusal does not say '$text'"; }
  [ -z "$(squeue -h)" ] || { squeue; fail "a refused manifest was submitted"; }
  expect_no_file jobs/.texkit-batch/bad.batch
}
ok1='mipgen in/c1.png -o out/r1.tx' ok2='# a comment'
refused 3 "'ls' is not a texkit tool" "$ok1" "$ok2" 'ls -l in'
refused 3 "'maketx' is not a texkit tool" "$ok1" "$ok2" 'maketx in/c2.png -o out/r2.tx'
refused 3 "no -o OUTPUT" "$ok1" "$ok2" 'mipgen in/c2.png'
refused 3 "-o -" "$ok1" "$ok2" 'mipgen in/c2.png -o -'
refused 3 "-o -" "$ok1" "$ok2" 'mipgen in/c2.png --output=-'
refused 4 "also the output of line 1" "$ok1" "$ok2" '' 'mipgen in/c2.png -o out/../out/r1.tx'
refused 3 "not closed" "$ok1" "$ok2" "mipgen 'in/c2.png -o out/r2.tx"
refused 3 "a backslash at the end" "$ok1" "$ok2" 'mipgen in/c2.png -o out/r2.tx \' "$ok1"
printf '# nothing\n\n   \n' >jobs/bad.batch
expect_exit 2 texkit-batch submit jobs/bad.batch
expect_one_line_error texkit-batch "jobs/bad.batch: no jobs"
ls -l "$logs" | diff logs_before.txt - || fail "a refused submit changed the log dir of the last one"
scontrol -o show job | wc -l | diff jobs_before.txt - || fail "Slurm knows of more jobs after the refusals"
# Words are never run by a shell: $(...) stays a word.
printf '%s\n' 'mipgen "$(touch pwned)" -o out/p.tx' >jobs/bad.batch
expect_exit 1 texkit-batch run jobs/bad.batch
expect_no_file jobs/pwned pwned

# Without Slurm: say what to do instead.
mkdir nosbatch
find /usr/bin -maxdepth 1 ! -name sbatch ! -name bin -exec ln -s -t nosbatch {} +
expect_exit 1 env PATH="$PWD/nosbatch:$TEXKIT_BIN" texkit-batch submit jobs/all.batch
expect_one_line_error texkit-batch "no sbatch: Slurm is not installed here; use 'texkit-batch run"
echo "batch: run and submit agree; refusals submit nothing"
