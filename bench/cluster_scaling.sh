#!/usr/bin/env bash
# The figures of docs/scaling.md, measured on this machine:
#   1. the start-up cost of a tool process (mipgen --version; a 1x1 bake),
#      and what it loads (shared libraries, their bytes);
#   2. batch mode: N textures in one process (build/bench/texkit_bench_batch)
#      against one mipgen process a texture, at 64^2 and 1024^2, and that
#      both give the same bytes;
#   3. the file-system traffic of one 1024^2 bake (strace: metadata calls,
#      bytes read and written);
#   4. on a real one-node Slurm cluster (tests/cli/cluster/slurm.bash): the
#      cost of one `srun`, and the throughput of a job array of tiny bakes.
# Each time is the median of ROUNDS runs.
#
#   bench/cluster_scaling.sh [ROUNDS]     (default 5; run as root for part 4)
# Environment: TEXKIT_BIN (default build/tools), BENCH_OUT (default bench/out)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
batch_bin=${TEXKIT_BATCH:-$root/build/bench/texkit_bench_batch}
out=${BENCH_OUT:-$here/out}/scaling
rounds=${1:-5}
rm -rf "$out" && mkdir -p "$out"
source "$here/lib.sh"
for t in oiiotool strace /usr/bin/time "$batch_bin"; do
  command -v "$t" >/dev/null || { echo "missing $t (make deps; make build)" >&2; exit 1; }
done
BENCH_TIMES="$out/times.txt"
: >"$BENCH_TIMES"
echo "machine: $(cpu_name), $(nproc) CPUs; $(date -u +%Y-%m-%d)"

# --- 1. Start-up
oiiotool --pattern constant:color=0.5 1x1 3 -d uint8 -o "$out/one.png"
for r in $(seq "$rounds"); do
  measure version "$bin/mipgen" --version
  measure one "$bin/mipgen" "$out/one.png" -o "$out/one.tx"
done
libs=$(ldd "$bin/mipgen" | awk '$3 ~ /^\// {print $3}')
nlibs=$(wc -l <<<"$libs")
libmb=$(du -cLb $libs | tail -1 | awk '{printf "%.0f", $1 / 1048576}')
echo "start-up: mipgen --version $(col version 2) s, a 1x1 bake $(col one 2) s (peak $(col one 3) KB);" \
  "$nlibs shared libraries, $libmb MiB"

# --- 2. Batch mode
batch() {  # SIZE COUNT
  local size=$1 n=$2 i
  mkdir -p "$out/src$size" "$out/proc$size" "$out/batch$size"
  for i in $(seq "$n"); do
    oiiotool --pattern noise:type=uniform:min=0:max=1:seed=$i ${size}x${size} 3 -d uint8 -o "$out/src$size/t$i.png"
  done
  for r in $(seq "$rounds"); do
    measure "proc$size" bash -c 'for f in "$1"/*.png; do n=${f##*/}; "$2" "$f" -o "$3/${n%.png}.tx" --wrap periodic; done' \
      _ "$out/src$size" "$bin/mipgen" "$out/proc$size"
    measure "batch$size" "$batch_bin" "$out/batch$size" "$out/src$size"/*.png
  done
  for f in "$out/proc$size"/*.tx; do
    cmp -s "$f" "$out/batch$size/${f##*/}" || { echo "batch mode made other bytes: ${f##*/}" >&2; exit 1; }
  done
  local p b
  p=$(col "proc$size" 2); b=$(col "batch$size" 2)
  echo "batch mode, $n textures of ${size}^2: a process each $p s ($(awk -v t="$p" -v n="$n" 'BEGIN {printf "%.3f", t / n}') s a texture)," \
    "one process $b s ($(awk -v t="$b" -v n="$n" 'BEGIN {printf "%.3f", t / n}') s a texture): $(awk -v p="$p" -v b="$b" 'BEGIN {printf "%.2f", b / p}')x; same bytes"
}
batch 64 40
batch 1024 10

# --- 3. File-system traffic of one 1024^2 bake
src=$out/src1024/t1.png
strace -f -qq -o "$out/strace.txt" -e trace=%file,%desc,rename,renameat,renameat2 "$bin/mipgen" "$src" -o "$out/fs.tx" --wrap periodic
calls() { grep -cE "^[0-9]+ +($1)\(" "$out/strace.txt" || true; }
bytes() { grep -E "^[0-9]+ +($1)\(" "$out/strace.txt" | awk '{n = $NF; if (n ~ /^[0-9]+$/) s += n} END {printf "%.1f", s / 1048576}'; }
echo "file system, one 1024^2 bake ($(du -b "$src" | cut -f1) B in, $(du -b "$out/fs.tx" | cut -f1) B out):" \
  "$(calls 'openat|open') opens, $(calls 'stat|lstat|fstat|newfstatat|statx|access|faccessat|faccessat2|readlink') stats," \
  "$(calls 'rename|renameat|renameat2') rename, $(calls 'unlink|unlinkat') unlinks, $(calls 'getdents64') directory reads;" \
  "$(bytes 'read|pread64') MiB read, $(bytes 'write|pwrite64') MiB written (libraries mapped, not read)"
opened_libs=$(grep -cE 'openat\(.*\.so' "$out/strace.txt" || true)
echo "  of the opens, $opened_libs are shared libraries and plugins (the start-up)"

# --- 4. Slurm
if [ "$(id -u)" != 0 ] || ! command -v slurmctld >/dev/null; then
  echo "slurm: skipped (needs root and slurm-wlm)"
  exit 0
fi
(
  cd "$out"
  fail() { echo "FAIL: $*" >&2; exit 1; }
  source "$root/tests/cli/cluster/slurm.bash"
  start_slurm "$(nproc)"
  for r in $(seq "$rounds"); do
    measure srun_true srun --quiet -N1 -n1 -c1 true
    measure srun_one srun --quiet -N1 -n1 -c1 "$bin/mipgen" "$out/one.png" -o "$out/one_srun.tx"
  done
  echo "slurm: one srun of true $(col srun_true 2) s; of a 1x1 bake $(col srun_one 2) s (locally $(col one 2) s)"
  tasks=100
  mkdir -p "$out/array"
  cat >"$out/array.sh" <<EOF
#!/bin/bash
exec "$bin/mipgen" "$out/src64/t\$(( (SLURM_ARRAY_TASK_ID % 40) + 1 )).png" -o "$out/array/a\$SLURM_ARRAY_TASK_ID.tx" --wrap periodic
EOF
  t0=$(date +%s.%N)
  sbatch --quiet --wait --array=1-$tasks --cpus-per-task=1 -o /dev/null "$out/array.sh"
  t1=$(date +%s.%N)
  made=$(ls "$out/array" | wc -l)
  [ "$made" = "$tasks" ] || fail "the array made $made of $tasks textures"
  awk -v a="$t0" -v b="$t1" -v n="$tasks" -v c="$(nproc)" 'BEGIN {
    s = b - a; printf "slurm: a job array of %d 64^2 bakes on one node of %d CPUs: %.1f s, %.2f tasks/s, %.0f tasks/hour\n", n, c, s, n / s, 3600 * n / s }'
  # The same 100 bakes through texkit-batch, one line a task and ten.
  for i in $(seq $tasks); do echo "mipgen src64/t$(( (i % 40) + 1 )).png -o batch/b$i.tx --wrap periodic"; done >"$out/all.batch"
  for l in 1 10; do
    rm -rf "$out/batch" && mkdir -p "$out/batch"
    t0=$(date +%s.%N)
    "$bin/texkit-batch" submit "$out/all.batch" --lines-per-task $l 2>/dev/null || fail "texkit-batch submit --lines-per-task $l"
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" -v n="$tasks" -v l="$l" 'BEGIN {
      s = b - a; printf "slurm: texkit-batch submit of the %d bakes, --lines-per-task %d: %.1f s, %.0f textures/hour\n", n, l, s, 3600 * n / s }'
  done
)
