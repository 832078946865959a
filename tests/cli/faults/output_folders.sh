# An output folder that is missing, is a file, or cannot be written (read
# only): exit 1 before any work, one line that names the output and the
# reason, nothing left. A read-only folder is tested as an unprivileged user
# (root writes anywhere): the current one, or nobody through setpriv when this
# runs as root; and as a read-only tmpfs where mount works.
source "$TEXKIT_CLI_LIB"
make_checker src.png 32
for tool_args in "mipgen src.png out.tx" "bumpnormal src.png out.png"; do
  read -r tool input out <<<"$tool_args"
  expect_exit 1 "$tool" "$input" -o "no/such/$out"
  expect_one_line_error "$tool" "no/such/$out"
  grep -q "No such file or directory" err.txt || { cat err.txt; fail "$tool: the missing folder is not named as missing"; }
  expect_exit 1 "$tool" "$input" -o "src.png/$out"
  expect_one_line_error "$tool" "src.png/$out"
  grep -q "is not a folder" err.txt || { cat err.txt; fail "$tool: no 'is not a folder'"; }
done
mkdir ro
chmod 555 ro
as_user() { "$@"; }
if [ "$(id -u)" -eq 0 ]; then
  as_user() { setpriv --reuid=65534 --regid=65534 --clear-groups -- "$@"; }
  chmod o+rx . && chmod o+r src.png
fi
expect_exit 1 as_user mipgen src.png -o ro/out.tx
expect_one_line_error mipgen "ro/out.tx"
grep -q "Permission denied" err.txt || { cat err.txt; fail "the read-only folder: no 'Permission denied'"; }
[ -z "$(ls -A ro)" ] || fail "something was left in the read-only folder: $(ls -A ro)"
mkdir rofs
if mount -t tmpfs -o ro,size=64k tmpfs rofs 2>/dev/null; then
  trap 'umount "$PWD/rofs" 2>/dev/null || true' EXIT
  expect_exit 1 mipgen src.png -o rofs/out.tx
  expect_one_line_error mipgen "rofs/out.tx"
  grep -q "Read-only file system" err.txt || { cat err.txt; fail "the read-only file system is not named"; }
fi
expect_no_temporaries
