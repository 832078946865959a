# The samples build on a real one-node Slurm cluster (issue 13): the rules
# unchanged, every command run by `srun` through make's RUN prefix,
# cancelled mid-run by scancel and by SIGKILL and run again, gives byte for
# byte the outputs of a local `make -j2` with the same SOURCE_DATE_EPOCH
# (every file, sources included). The tools ran as Slurm
# jobs (the controller counts them), each with one CPU (--threads from
# SLURM_CPUS_PER_TASK, where the local build used every core), and a second
# make through Slurm has nothing to do.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/cluster/slurm.bash"
export LC_ALL=C
command -v make >/dev/null || skip "no make"
export SOURCE_DATE_EPOCH=1700000000
start_slurm 2
copy() { cp -r "$TEXKIT_SRC/samples" "$1" && rm -rf "$1/out"; }
build() { make -C "$1" -j2 TEXKIT_BIN="$TEXKIT_BIN" "${@:2}" >"$1.log" 2>&1 || { cat "$1.log"; slurm_logs; fail "make in $1 failed"; }; }
RUN='srun --quiet -N1 -n1 -c1'

copy local
build local
# Faults first: the cluster build is cancelled twice mid-run, once by
# scancel (SIGTERM: the tools remove their temporaries) and once by SIGKILL
# (as a node dies: a temporary stays until the next run that writes that
# output sweeps it). Nothing partial may appear at an output path, and the
# re-run completes the build.
copy cluster
cancel_mid_run() {  # SIGNAL MIN_TX: cancel the running jobs once MIN_TX pyramids exist
  # The tools are quick (most samples bake in tens of milliseconds), so a
  # cancel can miss every job; the build is then whole, and the next try
  # starts again from nothing (at most three tries).
  local try
  for try in 1 2 3; do
    make -C cluster -j2 TEXKIT_BIN="$TEXKIT_BIN" RUN="$RUN" >>cancelled.log 2>&1 &
    local make_pid=$! running="" sent=""
    # Until make ends: a job can end between squeue and scancel (scancel then
    # fails), so try again on the next running one.
    while kill -0 $make_pid 2>/dev/null; do
      if [ -z "$sent" ] && [ "$(find cluster/out -name '*.tx' 2>/dev/null | wc -l)" -ge "$2" ]; then
        running=$(squeue -h -t R -o %i | head -2)
        if [ -n "$running" ]; then
          if [ "$1" = KILL ]; then
            scancel --signal=KILL --full $running 2>/dev/null && sent=$running
          else
            scancel $running 2>/dev/null && sent=$running
          fi
        fi
      fi
      sleep 0.05
    done
    if ! wait $make_pid; then
      cancelled=$((cancelled + 1))
      break
    fi
    echo "(make finished before a cancel reached a job: try $try)"
    [ "$try" = 3 ] || rm -rf cluster/out
  done
  # A job ended by SIGTERM removed its temporary; one killed may leave it
  # (the next run that writes that output sweeps it).
  local left; left=$(find cluster/out -name '.*.tmp-*' | wc -l)
  if [ "$1" = TERM ]; then
    expect_no_temporaries cluster/out
  elif [ "$left" != 0 ]; then
    echo "(after KILL: $left temporaries of killed runs, to be swept)"
  fi
  # Whatever exists at an output path is whole: OpenImageIO reads every
  # image the interrupted build left.
  local f
  while read -r f; do
    oiiotool -q "$f" --printstats >/dev/null 2>&1 || fail "$f: partial after a cancel ($1)"
  done < <(find cluster/out -type f \( -name '*.tx' -o -name '*.exr' -o -name '*.png' \) ! -name '.*')
}
cancelled=0
cancel_mid_run TERM 2
cancel_mid_run KILL 5
[ "$cancelled" -ge 1 ] || fail "no cancel interrupted the build"
build cluster RUN="$RUN"
grep -qi "warning" cluster.log && { cat cluster.log; fail "the cluster build printed warnings"; }
# Every command that made a file ran through srun (none ran locally), and
# Slurm knows each as a job.
cat cancelled.log cluster.log >all.log
ran=$(grep -cE '^srun --quiet' all.log || true)
direct=$(grep -E '^(mipgen|bumpnormal|spheremap|cubemap2sphere|shadowbake|texrender|oiiotool|awk) ' all.log | head -3 || true)
[ -z "$direct" ] || fail "commands run outside Slurm: $direct"
jobs=$(squeue -h -t all -o %i | wc -l)
[ "$jobs" -ge "$ran" ] && [ "$ran" -ge 40 ] || fail "$ran srun commands in make's logs, $jobs jobs known to Slurm"

(cd local/out && find . -type f | sort) >files_local.txt
(cd cluster/out && find . -type f | sort) >files_cluster.txt
diff files_local.txt files_cluster.txt >diff.txt || { cat diff.txt; fail "the cluster build made other files"; }
while read -r f; do
  cmp -s "local/out/$f" "cluster/out/$f" || fail "$f differs between the local and the cluster build"
done <files_local.txt
# Nothing left to do, and no temporaries (the SIGKILLed run's were swept).
make -C cluster -q TEXKIT_BIN="$TEXKIT_BIN" RUN="$RUN" || fail "make -q after the cluster build: out of date"
expect_no_temporaries cluster/out
echo "$ran jobs through Slurm; $(wc -l <files_local.txt) files identical"
