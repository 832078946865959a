# Helpers of the texkit-batch cases (sourced after slurm.bash; the .bash name
# keeps this file from being registered as a case).

# seconds_since START: the seconds since START (date +%s.%N), to 0.1 s.
seconds_since() { awk -v s="$1" -v e="$(date +%s.%N)" 'BEGIN {printf "%.1f", e - s}'; }

# report_says TEXT: the last command's stderr (err.txt) has a line that holds TEXT.
report_says() { grep -qF -- "$1" err.txt || { cat err.txt; fail "the report does not say '$1'"; }; }

# array_tasks JOB: one line for each task of the array job JOB, as Slurm
# keeps them (scontrol -o show job; finished tasks stay for MinJobAge).
array_tasks() { scontrol -o show job "$1" | grep "ArrayJobId=$1 "; }
