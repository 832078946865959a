#!/usr/bin/env bash
# Issue 20's start-up goals, side by side in one run:
#  1. TOOL --version, every tool: wall and peak memory (median of ROUNDS);
#  2. a 256x256 RGBA8 PNG -> tiled zip .tx, whole process: mipgen vs maketx;
#  3. 100 such textures, one Makefile rule each, make -j2: these tools vs
#     REF_BIN's (the tools of an earlier commit, when given).
#
#   bench/startup.sh [ROUNDS]        (default 10)
# Environment: TEXKIT_BIN (default build/tools), REF_BIN (optional: another
# build's tools folder, e.g. of the commit before issue 20), BENCH_OUT.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
ref=${REF_BIN:-}
out=${BENCH_OUT:-$here/out}/startup
rounds=${1:-10}
rm -rf "$out" && mkdir -p "$out"
source "$here/lib.sh"
BENCH_TIMES="$out/times.txt"
: >"$BENCH_TIMES"
echo "machine: $(nproc) CPUs, $(cpu_name)"

# measure_ms LABEL CMD...: like measure, with the wall time in milliseconds
# from bash's clock (/usr/bin/time's is in hundredths of a second).
measure_ms() {
  local label=$1; shift
  local t0=$EPOCHREALTIME
  /usr/bin/time -f "%M" -o "$out/peak.txt" "$@" >/dev/null 2>"$out/$label.err" || { cat "$out/$label.err" >&2; exit 1; }
  local t1=$EPOCHREALTIME
  echo "$label $(echo "($t1 - $t0) * 1000" | bc -l) $(cat "$out/peak.txt")" >>"$BENCH_TIMES"
}
tools="mipgen bumpnormal spheremap cubemap2sphere shadowbake texrender"
for r in $(seq "$rounds"); do
  for t in $tools; do
    measure_ms "new-$t" "$bin/$t" --version
    [ -z "$ref" ] || measure_ms "ref-$t" "$ref/$t" --version
  done
done
printf '%-16s %10s %10s %10s %10s\n' "--version" "wall ms" "peak MiB" "ref ms" "ref MiB"
for t in $tools; do
  printf '%-16s %10.1f %10.1f' "$t" "$(col "new-$t" 2)" "$(echo "$(col "new-$t" 3) / 1024" | bc -l)"
  [ -z "$ref" ] && { echo; continue; }
  printf ' %10.1f %10.1f\n' "$(col "ref-$t" 2)" "$(echo "$(col "ref-$t" 3) / 1024" | bc -l)"
done

oiiotool --pattern fill:topleft=1,0,0,1:topright=0,1,0,1:bottomleft=0,0,1,0.5:bottomright=1,1,1,1 256x256 4 \
  --pattern noise:type=gaussian:mean=0:stddev=0.05:seed=1 256x256 4 --add -d uint8 -o "$out/small.png"
for r in $(seq "$rounds"); do
  measure_ms "mipgen-256" "$bin/mipgen" "$out/small.png" -o "$out/m.tx" --filter box --compression zip
  measure_ms "maketx-256" maketx "$out/small.png" -o "$out/x.tx" --filter box --compression zip --tile 64 64
done
m=$(col mipgen-256 2) x=$(col maketx-256 2)
echo "256^2 PNG -> .tx: mipgen ${m} ms, maketx ${x} ms, ratio $(echo "$m / $x" | bc -l | cut -c1-5)"

mkdir -p "$out/many"
for i in $(seq 100); do cp "$out/small.png" "$out/many/t$i.png"; done
cat >"$out/many/Makefile" <<'MK'
SRC := $(wildcard t*.png)
all: $(SRC:.png=.tx)
%.tx: %.png
	$(BIN)/mipgen $< -o $@ --threads 1
MK
many() {  # BIN label
  for r in $(seq 3); do
    rm -f "$out"/many/*.tx
    /usr/bin/time -f "$2 %e %M" -a -o "$BENCH_TIMES" make -s -C "$out/many" -j2 BIN="$1" >/dev/null
  done
}
many "$bin" make-new
[ -z "$ref" ] || many "$ref" make-ref
n=$(col make-new 2)
echo -n "100 textures, make -j2: ${n} s"
[ -z "$ref" ] && { echo; exit 0; }
o=$(col make-ref 2)
echo ", before ${o} s, ratio $(echo "$n / $o" | bc -l | cut -c1-5)"
