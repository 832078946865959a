# Helpers for the bench scripts (sourced): timing with /usr/bin/time into a
# times file, and medians.
#   BENCH_TIMES  the file "label seconds peak-KB" lines go to

# measure LABEL CMD...: runs CMD, appends "LABEL wall-seconds peak-KB".
measure() {
  local label=$1; shift
  /usr/bin/time -f "$label %e %M" -a -o "$BENCH_TIMES" "$@" >/dev/null 2>"$out/$label.err" ||
    { cat "$out/$label.err" >&2; exit 1; }
}

median() { sort -n | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

# col LABEL N: the median of column N (2: seconds, 3: peak KB) for LABEL.
col() { awk -v l="$1" -v c="$2" '$1==l {print $c}' "$BENCH_TIMES" | median; }

cpu_name() { lscpu | awk -F: '/Model name/ {gsub(/^ +/,"",$2); print $2; exit}'; }
