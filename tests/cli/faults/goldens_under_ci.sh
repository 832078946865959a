# TEXKIT_UPDATE_GOLDENS=1 would make every golden case pass by rewriting its
# golden: under CI (CI set, not "false" or "0") it is refused, and the case
# fails, with one line; outside CI it still updates. (A fake source tree:
# nothing of the real one is written.)
source "$TEXKIT_CLI_LIB"
make_checker img.png 8
try_update() {  # try_update CI: golden_ok under TEXKIT_UPDATE_GOLDENS=1, in a subshell
  (export TEXKIT_SRC=$PWD/fake TEXKIT_UPDATE_GOLDENS=1 CI=$1; golden_ok img.png case/img.png) >update.txt 2>&1
}
for ci in true 1 yes; do
  if try_update $ci; then cat update.txt; fail "CI=$ci: TEXKIT_UPDATE_GOLDENS=1 was accepted"; fi
  grep -q "^FAIL: TEXKIT_UPDATE_GOLDENS=1 is refused under CI" update.txt || { cat update.txt; fail "CI=$ci: no refusal"; }
  expect_no_file fake/tests/cli/golden/case/img.png
done
for ci in "" false 0; do
  try_update "$ci" || { cat update.txt; fail "CI='$ci': the update failed"; }
  same_bytes img.png fake/tests/cli/golden/case/img.png
  rm -r fake
done
