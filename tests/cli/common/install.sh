# Installing: `cmake --install` (here staged with DESTDIR) puts every tool
# and texkit-batch in bin, OpenImageIO's plugin in lib/texkit (where the
# installed tools find it), every man page in share/man (section 1, and texrender.5) and every
# bash completion in share/bash-completion/completions; `make install
# PREFIX=...` does the same, and the tools then run from the PATH.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
build=$(cd "$TEXKIT_BIN/.." && pwd)

# installed_ok ROOT: ROOT (a prefix) holds all of it.
installed_ok() {
  local root=$1 tool page
  for tool in $TEXKIT_TOOLS; do
    [ -x "$root/bin/$tool" ] || fail "$root/bin/$tool is not installed"
    "$root/bin/$tool" --version >version.txt || fail "the installed $tool does not run"
    grep -q "^$tool (texkit) " version.txt || fail "the installed $tool --version: $(cat version.txt)"
    same_bytes "$root/share/bash-completion/completions/$tool" "$build/completion/$tool"
    # OpenImageIO's plugin, found beside the installed tool (issue 20).
    "$root/bin/$tool" --version -v >version.txt || fail "the installed $tool --version -v does not run"
    grep -q "^plugin: $root/bin/../lib.*/texkit/texkit-oiio.so (OpenImageIO " version.txt ||
      fail "the installed $tool does not find its plugin: $(cat version.txt)"
  done
  for page in "$TEXKIT_SRC"/man/*.1; do
    same_bytes "$root/share/man/man1/$(basename "$page")" "$page"
  done
  same_bytes "$root/share/man/man5/texrender.5" "$TEXKIT_SRC/man/texrender.5"
  # texkit-batch, a script: with its version configured in.
  "$root/bin/texkit-batch" --version >version.txt || fail "the installed texkit-batch does not run"
  grep -qx "texkit-batch (texkit) [0-9.]*" version.txt || fail "the installed texkit-batch --version: $(cat version.txt)"
  # Nothing of the tools' is left out: a tool of tools/ is installed with its page.
  for dir in "$TEXKIT_SRC"/tools/*/; do
    tool=$(basename "$dir")
    [ -x "$root/bin/$tool" ] && [ -f "$root/share/man/man1/$tool.1" ] || fail "tools/$tool is not installed with its man page"
  done
}

# cmake --install, staged.
DESTDIR=$PWD/stage cmake --install "$build" --prefix /opt/texkit >install.log
installed_ok "$PWD/stage/opt/texkit"
[ ! -e /opt/texkit/bin/mipgen ] || [ /opt/texkit/bin/mipgen -ot install.log ] || fail "DESTDIR was not honoured"

# make install PREFIX=... (the build is up to date: -o build does not remake it).
make -s -C "$TEXKIT_SRC" -o build install BUILD="$build" PREFIX="$PWD/prefix" >make.log
installed_ok "$PWD/prefix"
grep -q "which is not on your PATH" make.log || { cat make.log; fail "make install does not say that PREFIX/bin is not on the PATH"; }
PATH="$PWD/prefix/bin:$PATH" make -s -C "$TEXKIT_SRC" -o build install BUILD="$build" PREFIX="$PWD/prefix" >make.log
grep -q "on your PATH$" make.log || { cat make.log; fail "make install does not say that the tools are on the PATH"; }
# From the PATH, with a man page and completion that find them.
export PATH="$PWD/prefix/bin:$PATH"
[ "$(command -v mipgen)" = "$PWD/prefix/bin/mipgen" ] || fail "mipgen on the PATH is $(command -v mipgen)"
oiiotool --pattern checker:width=4:height=4 16x16 3 -d uint8 -o in.png
expect_exit 0 mipgen in.png -o in.tx
[ -s in.tx ] || fail "the installed mipgen wrote nothing"
if command -v man >/dev/null; then
  MANPATH="$PWD/prefix/share/man" man -w 5 texrender | grep -q "prefix/share/man/man5/texrender.5" || fail "man does not find texrender(5)"
fi
[ "$(bash -c "source '$PWD/prefix/share/bash-completion/completions/mipgen'; complete -p mipgen")" = "complete -F _texkit_mipgen mipgen" ] ||
  fail "the installed completion does not register"
# DESTDIR through make.
make -s -C "$TEXKIT_SRC" -o build install BUILD="$build" PREFIX=/usr DESTDIR="$PWD/pkg" >make.log
installed_ok "$PWD/pkg/usr"
echo "install: tools, man pages and completion, by cmake and by make"
