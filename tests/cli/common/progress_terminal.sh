# Progress on a terminal (a pty from script(1)): every tool draws one line
# redrawn in place, "\rTOOL: STAGE done/total  P%  ETA T\e[K", and erases it
# at the end; with -q nothing; with -v the stage lines sit on lines of their
# own. When stderr is a file there is no progress (quiet_verbose.sh).
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
command -v script >/dev/null || { echo "no script(1) to make a pty"; exit 77; }
small_inputs

# on_tty FILE CMD...: runs CMD with stdin, stdout and stderr on a pty; what
# the pty showed goes to FILE.
on_tty() {
  local file=$1; shift
  script -qec "$(printf '%q ' "$@")" /dev/null </dev/null >"$file" || fail "'$*' failed on a pty: $(cat -v "$file")"
}

for tool in $TEXKIT_TOOLS; do
  # shellcheck disable=SC2046
  set -- $(base_args "$tool")
  # (bumpnormal's checker at --scale 1 is steep, and says so after the
  # progress line: gently here, so that the erase ends what the pty shows)
  [ "$tool" != bumpnormal ] || set -- "$@" --scale 0.02
  on_tty tty.txt "$tool" "$@"
  grep -q $'\r'"$tool: [a-z]" tty.txt || { cat -v tty.txt; fail "$tool: no progress line on a terminal"; }
  grep -qE "[0-9]+/[0-9]+  [0-9]+%"$'\033\\[K' tty.txt || { cat -v tty.txt; fail "$tool: the line has no count and share"; }
  [ "$(tail -c 4 tty.txt | od -An -c | tr -d ' ')" = '\r033[K' ] || { cat -v tty.txt; fail "$tool: the progress line is not erased at the end"; }
  on_tty quiet.txt "$tool" "$@" -q
  [ ! -s quiet.txt ] || { cat -v quiet.txt; fail "$tool -q: something on the terminal"; }
  on_tty verbose.txt "$tool" "$@" -v
  # Drop the drawn lines (from a carriage return to the erase), then the
  # pty's carriage returns: what is left are whole lines of the log.
  sed $'s/\r[^\r]*\033\\[K//g' verbose.txt | tr -d '\r' >log.txt
  if grep -v "^$tool: " log.txt; then cat -v verbose.txt; fail "$tool -v: a log line mixed with progress"; fi
  grep -qE "^$tool: [a-z][a-z 0-9/]*: [0-9]+/[0-9]+ in " log.txt || { cat -v verbose.txt; fail "$tool -v: no stage line"; }
  on_tty forced.txt "$tool" "$@" -q --progress
  grep -q $'\r'"$tool: " forced.txt || { cat -v forced.txt; fail "$tool -q --progress: no progress"; }
  rm -f out.*
done

# The ETA: a run of a second or so shows the time left, which counts down.
on_tty eta.txt spheremap sky.exr -o big.exr --size 768
tr '\r' '\n' <eta.txt | grep -E "^spheremap: mapping rows [0-9]+/768  [0-9]+%  ETA [0-9]+s" >etas.txt ||
  { cat -v eta.txt; fail "no ETA while mapping"; }
echo "ETA lines: $(wc -l <etas.txt), from '$(head -1 etas.txt)' to '$(tail -1 etas.txt)'"
awk '{done = $4; sub("/.*", "", done); if (done + 0 < last) bad = 1; last = done + 0} END {exit bad}' etas.txt ||
  fail "the rows done go backwards"
echo "progress on a terminal: alike in every tool"
