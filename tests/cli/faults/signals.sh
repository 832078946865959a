# SIGINT, SIGTERM and SIGHUP while a tool writes: the temporary is removed,
# nothing appears at the output, and the status is 128 + the signal's number
# (130, 143, 129), the default action re-raised after the clean-up. The tools
# here write through one AtomicFile each: spheremap (a big cube map) and
# bumpnormal (a MIP-mapped EXR); mipgen's and texrender's are in their own
# cases (mipgen/interrupt.sh, texrender/contract.sh).
source "$TEXKIT_CLI_LIB"
oiiotool --pattern fill:top=0.2,0.4,1.0:bottom=0.9,0.7,0.4 1024x512 3 -d float -o sky.exr
for sig in INT TERM HUP; do
  interrupt_while_writing $sig spheremap sky.exr -o cube.exr --input-layout latlong --layout cube --size 1024
  expect_no_file cube.exr
done
interrupt_while_writing TERM bumpnormal --procedural fbm --size 1024x1024 -o n.exr --kind slopes --mip
expect_no_file n.exr
# The numbers the shell reports, spelled out.
[ "$((128 + $(kill -l INT)))" -eq 130 ] && [ "$((128 + $(kill -l TERM)))" -eq 143 ] || fail "unexpected signal numbers"
