# -u decides by content, never by file times (issue 13: on a cluster each
# node has its own clock, and a file's time is that of whichever node or file
# server wrote it). For each tool that reads an image: an input dated in the
# future and an output dated in the past are still up to date; new input
# bytes with an output dated in the future are rebuilt. Under Slurm the
# default --threads is the job's CPU share (SLURM_CPUS_PER_TASK), as every
# tool's -v says.
source "$TEXKIT_CLI_LIB"
make_checker in.png 32
make_sky sky.exr 64 32
oiiotool --pattern fill:top=0:bottom=1 32x32 1 -d uint8 -o height.png
run() {  # TOOL INPUT OUTPUT [options]
  local tool=$1 input=$2 output=$3; shift 3
  expect_exit 0 "$tool" "$input" -o "$output" -u -v "$@"
}
check() {  # TOOL INPUT OUTPUT NEWINPUT [options]
  local tool=$1 input=$2 output=$3 new=$4; shift 4
  run "$tool" "$input" "$output" "$@"
  local ino; ino=$(stat -c %i "$output")
  touch -d '+1 day' "$input"
  touch -d '2001-01-01' "$output"
  run "$tool" "$input" "$output" "$@"
  grep -q "up to date" err.txt || { cat err.txt; fail "$tool: -u redid an output older than its (unchanged) input"; }
  [ "$(stat -c %i "$output")" = "$ino" ] || fail "$tool: -u rewrote an up-to-date output"
  [ "$(stat -c %Y "$output")" -gt 1000000000 ] || fail "$tool: -u did not set the output's time to now"
  cp "$new" "$input"
  touch -d '2001-01-01' "$input"
  touch -d '+1 day' "$output"
  run "$tool" "$input" "$output" "$@"
  if grep -q "up to date" err.txt; then fail "$tool: -u kept an output made from other bytes because it looked newer"; fi
  [ "$(stat -c %i "$output")" != "$ino" ] || fail "$tool: not rewritten"
}
oiiotool --pattern constant:color=0.2,0.4,0.6 32x32 3 -d uint8 -o other.png
oiiotool --pattern fill:top=1:bottom=0 32x32 1 -d uint8 -o other_height.png
oiiotool sky.exr --mulc 0.5 -o other_sky.exr
check mipgen in.png in.tx other.png
check bumpnormal height.png normal.exr other_height.png
check spheremap sky.exr sphere.exr other_sky.exr --size 32

# --threads defaults to SLURM_CPUS_PER_TASK, and the bytes do not change.
mipgen in.png -o t1.tx --threads 1
SLURM_CPUS_PER_TASK=2 mipgen in.png -o t2.tx
same_bytes t1.tx t2.tx
SLURM_CPUS_PER_TASK=abc expect_exit 2 mipgen in.png -o t3.tx
grep -q -- "--threads" err.txt || { cat err.txt; fail "a bad SLURM_CPUS_PER_TASK is not named as --threads"; }
mipgen --help >help.txt
grep -q "SLURM_CPUS_PER_TASK" help.txt || fail "--help does not say that SLURM_CPUS_PER_TASK sets --threads"
expect_no_temporaries
# The bytes are the same at any thread count by design, so they cannot show
# that SLURM_CPUS_PER_TASK was heeded: under -v each tool says how many
# threads it uses, one line "TOOL: using N threads". N is one more than the
# cores here, so that a tool that ignored it (every core) says another N;
# --threads overrides it; without -v nothing is said.
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
n=$(($(nproc) + 1))
mkdir threads
cd threads
small_inputs
for tool in $TEXKIT_TOOLS; do
  # shellcheck disable=SC2046
  set -- $(base_args "$tool")
  SLURM_CPUS_PER_TASK=$n expect_exit 0 "$tool" "$@" -v
  [ "$(grep -c ": using [0-9]* threads\?$" err.txt)" -eq 1 ] || { cat err.txt; fail "$tool -v does not say its thread count once"; }
  grep -qx "$tool: using $n threads" err.txt || { cat err.txt; fail "$tool -v under SLURM_CPUS_PER_TASK=$n does not say 'using $n threads'"; }
  SLURM_CPUS_PER_TASK=$n expect_exit 0 "$tool" "$@" -v --threads 1
  grep -qx "$tool: using 1 thread" err.txt || { cat err.txt; fail "$tool -v --threads 1 does not say 'using 1 thread'"; }
  SLURM_CPUS_PER_TASK=$n expect_exit 0 "$tool" "$@"
  ! grep -q ": using [0-9]* thread" err.txt || { cat err.txt; fail "$tool says its thread count without -v"; }
done
cd ..
expect_no_temporaries
