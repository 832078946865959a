# texkit-batch runs the tools installed beside it (issue 21, item 10), not
# only those of the PATH: the installed texkit-batch, run by its path or
# through a symbolic link, with a PATH that has no texkit tool, checks and
# runs its manifest; without the tools anywhere, it says so before any task.
source "$TEXKIT_CLI_LIB"
build=$(cd "$TEXKIT_BIN/.." && pwd)
DESTDIR=$PWD/stage cmake --install "$build" --prefix /opt/texkit >install.log
bin=$PWD/stage/opt/texkit/bin
mkdir jobs jobs/in jobs/out
make_checker jobs/in/c1.png 8
printf '%s\n' 'mipgen in/c1.png -o out/c1.tx' 'bumpnormal in/c1.png -o out/n1.png' >jobs/m.batch
nopath=/usr/bin:/bin
! PATH=$nopath command -v mipgen >/dev/null || fail "mipgen is on $nopath: this case tests nothing"
expect_exit 0 env PATH=$nopath "$bin/texkit-batch" run jobs/m.batch --jobs 1
grep -qx "texkit-batch: 2 of 2 done, 0 failed, 0 not run" err.txt || { cat err.txt; fail "the installed texkit-batch did not run its tools"; }
mipgen jobs/in/c1.png -o c1.tx
same_bytes jobs/out/c1.tx c1.tx
# Through a link elsewhere: the tools beside the file it links to.
mkdir links && ln -s "$bin/texkit-batch" links/tkb
rm -r jobs/out && mkdir jobs/out
expect_exit 0 env PATH=$nopath links/tkb run jobs/m.batch --jobs 1
[ -s jobs/out/n1.png ] || fail "texkit-batch through a link did not run bumpnormal"
# No tool beside it and none on the PATH: refused before anything runs.
mkdir alone && cp "$bin/texkit-batch" alone/
rm -r jobs/out jobs/.texkit-batch && mkdir jobs/out
expect_exit 1 env PATH=$nopath alone/texkit-batch run jobs/m.batch
expect_one_line_error texkit-batch "jobs/m.batch:1: mipgen: not installed beside texkit-batch ($PWD/alone) nor found on the PATH"
expect_no_file jobs/out/c1.tx jobs/.texkit-batch
echo "tools_beside: the installed texkit-batch runs the tools beside it"
