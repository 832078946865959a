# texkit-batch's contract, without a cluster: --help and --version as the
# tools print them, its man page lists the options --help declares, and
# usage errors are exit 2 with one line that says what to do.
source "$TEXKIT_CLI_LIB"
expect_exit 0 texkit-batch --version
want="texkit-batch (texkit) $(mipgen --version | awk '{print $3}')"
[ "$(cat out.txt)" = "$want" ] || fail "--version printed '$(cat out.txt)', expected '$want'"
check_man_matches_help texkit-batch "$TEXKIT_SRC/man/texkit-batch.1"
# Each subcommand's --help gives the usage of that subcommand (the first
# usage line is "Usage: texkit-batch submit ...", the others are indented
# under it): grepped for the subcommand run, not for submit's.
for sub in submit run report; do
  expect_exit 0 texkit-batch "$sub" --help
  grep -qE "^(Usage:|      ) texkit-batch $sub MANIFEST" out.txt || { cat out.txt; fail "'$sub --help' prints no usage of '$sub'"; }
done

# no_output: nothing is made by a usage error.
no_output() { expect_no_file .texkit-batch out; }
echo 'mipgen in.png -o out/in.tx' >m.batch
expect_exit 2 texkit-batch
grep -q "^texkit-batch: error: no subcommand" err.txt || fail "no arguments: $(cat err.txt)"
expect_usage_error texkit-batch frobnicate m.batch
expect_usage_error texkit-batch submit
expect_usage_error texkit-batch submit m.batch --no-such-option
grep -qF -- "--no-such-option: unknown option (see texkit-batch --help)" err.txt || fail "$(cat err.txt)"
expect_usage_error texkit-batch run m.batch --cpus 2
grep -qF "not an option of 'texkit-batch run'" err.txt || fail "$(cat err.txt)"
expect_usage_error texkit-batch submit m.batch --jobs 2
expect_usage_error texkit-batch run m.batch --jobs 0
expect_usage_error texkit-batch submit m.batch --max-running=two
expect_usage_error texkit-batch submit m.batch --cpus
expect_usage_error texkit-batch run m.batch other.batch
no_output
# A manifest that is not there is exit 1, as a tool's missing input is.
expect_exit 1 texkit-batch run missing.batch
expect_one_line_error texkit-batch "missing.batch: cannot read the manifest"
expect_exit 1 texkit-batch report m.batch
expect_one_line_error texkit-batch "no tasks here: 'texkit-batch submit m.batch' or 'texkit-batch run m.batch' first"
no_output
echo "texkit-batch: --help, --version, man page and usage errors"
