# texkit-batch checks every line's options with its tool (TOOL --check-args,
# issue 21, item 10) before anything runs or is submitted: a mistyped option
# or a bad value on any line refuses the manifest, exit 2, with the line's
# number and the tool's own error, and no task runs (not even the good lines).
source "$TEXKIT_CLI_LIB"
mkdir jobs jobs/in jobs/out
make_checker jobs/in/c1.png 8
# refused LINE TEXT [SUBCOMMAND]: m.batch is refused at LINE with TEXT; nothing ran.
refused() {
  expect_exit 2 texkit-batch "${3:-run}" jobs/m.batch
  expect_one_line_error texkit-batch "jobs/m.batch:$1: $2"
  expect_no_file jobs/.texkit-batch
  [ -z "$(ls jobs/out)" ] || fail "a refused manifest ran: $(ls jobs/out)"
}
printf '%s\n' '# two textures' 'mipgen in/c1.png -o out/c1.tx' 'mipgen in/c1.png -o out/c2.tx --wrp periodic' >jobs/m.batch
refused 3 "mipgen: error: --wrp: unknown option (did you mean --wrap?)"
# submit checks them too, before it looks for sbatch.
mkdir nosbatch
find /usr/bin -maxdepth 1 ! -name sbatch ! -name bin -exec ln -s -t nosbatch {} +
PATH="$PWD/nosbatch:$TEXKIT_BIN" refused 3 "mipgen: error: --wrp: unknown option" submit
# Values that need no input: the output's kind, options that go together.
printf '%s\n' 'mipgen in/c1.png -o out/c1.tx' 'mipgen in/c1.png -o out/c1.png' >jobs/m.batch
refused 2 "mipgen: error: out/c1.png: cannot tell the texture format from the name"
printf '%s\n' 'bumpnormal in/c1.png -o out/n.png' 'texrender scene.json -o out/d.png --aov depth' >jobs/m.batch
refused 2 "texrender: error: --aov: depth is data"
# Every bad line in one pass, in line order, whatever check finds it (the
# tool's, the job's form, another line's output), then their count.
printf '%s\n' 'mipgen in/c1.png -o out/c1.tx' 'mipgen in/c1.png -o out/c2.tx --wrp periodic' 'maketx in/c1.png -o out/m.tx' \
  'mipgen in/c1.png -o out/./c1.tx' 'mipgen in/c1.png' 'mipgen in/c1.png -o out/c5.tx --filter lanczos' >jobs/m.batch
expect_exit 2 texkit-batch run jobs/m.batch
printf '%s\n' "texkit-batch: error: jobs/m.batch:2: mipgen: error: --wrp: unknown option (did you mean --wrap?)" \
  "texkit-batch: error: jobs/m.batch:3: 'maketx' is not a texkit tool" \
  "texkit-batch: error: jobs/m.batch:4: out/./c1.tx: also the output of line 1" \
  "texkit-batch: error: jobs/m.batch:5: no -o OUTPUT" "texkit-batch: error: jobs/m.batch:6: mipgen: error: --filter: " \
  "texkit-batch: error: jobs/m.batch: 5 bad lines, and nothing ran" >want.txt
[ "$(wc -l <err.txt)" -eq 6 ] || { cat err.txt; fail "not one line for each bad line and one for their count"; }
while IFS=$'\t' read -r want got; do
  [[ $got == "$want"* ]] || fail "expected a line starting '$want', got '$got'"
done < <(paste -d '\t' want.txt err.txt)
expect_no_file jobs/.texkit-batch
[ -z "$(ls jobs/out)" ] || fail "a refused manifest ran: $(ls jobs/out)"
# A line whose input does not exist yet passes the check: the task fails
# alone (its input may be another line's output in a later run).
printf '%s\n' 'mipgen in/c1.png -o out/c1.tx' 'mipgen in/late.png -o out/late.tx' >jobs/m.batch
expect_exit 1 texkit-batch run jobs/m.batch --jobs 1
grep -qF "task 2 (out/late.tx): mipgen: error: in/late.png: " err.txt || { cat err.txt; fail "the missing input is not the task's failure"; }
[ -s jobs/out/c1.tx ] || fail "the good line did not run"
echo "check_args: every line's options are checked before anything runs"
