# mipgen(1)'s claim, tested as written (issue 21, item 8): of a linear HDR
# image with power-of-two sides, mipgen's box levels and maketx's agree, and
# idiff passes; they agree to the bit (maketx sums each 2x2 as the mean of
# its two row pairs, and so does mipgen). Values up to 5000 make a float ulp
# (0.0005) far above idiff's 1e-6: a sum in another order fails here.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:type=uniform:min=0:max=1:seed=7 256x128 3 --powc 8 --mulc 5000 -o studio.hdr
expect_exit 0 mipgen studio.hdr -o studio_box.exr --wrap periodic --filter box
expect_exit 0 maketx studio.hdr -o studio_maketx.exr --wrap periodic --filter box
idiff_ok studio_box.exr studio_maketx.exr -a
idiff_ok studio_box.exr studio_maketx.exr -a -fail 0 -warn 0
# The same of a float OpenEXR, and through a .tx.
oiiotool --pattern noise:type=uniform:min=0:max=1:seed=3 128x64 4 --powc 6 --mulc 800 -d float -o hdr.exr
expect_exit 0 mipgen hdr.exr -o hdr_box.tx --filter box --wrap clamp
expect_exit 0 maketx hdr.exr -o hdr_maketx.tx --filter box --wrap clamp
idiff_ok hdr_box.tx hdr_maketx.tx -a -fail 0 -warn 0
exit 0
