# texkit samples: make the source textures, bake them with the tools, and put
# everything in out/. Run through the top-level `make demo`, or here with
#   make TEXKIT_BIN=../build/tools
# The rules use -u and --depfile, as a game or film asset build would: a
# second `make` does nothing, and touching a source rebuilds what uses it.

TEXKIT_BIN ?= ../build/tools
MIPGEN := $(TEXKIT_BIN)/mipgen
BUMPNORMAL := $(TEXKIT_BIN)/bumpnormal
SPHEREMAP := $(TEXKIT_BIN)/spheremap
CUBEMAP2SPHERE := $(TEXKIT_BIN)/cubemap2sphere
TEXRENDER := $(TEXKIT_BIN)/texrender
SHADOWBAKE := $(TEXKIT_BIN)/shadowbake
OUT := out

SOURCES := $(OUT)/src/bricks.png $(OUT)/src/checker.png $(OUT)/src/sky.exr $(OUT)/src/odd.png
ASSETS := $(OUT)/bricks.tx $(OUT)/checker.tx $(OUT)/sky.exr $(OUT)/odd.tx \
  $(OUT)/rock_normal.png $(OUT)/rock_normal.tx $(OUT)/marble_height.exr $(OUT)/rock_slopes.exr \
  $(OUT)/sky_sphere.png $(OUT)/sky_cube.exr $(OUT)/sky_sphere_from_cube.png \
  $(OUT)/scene.png $(OUT)/scene_levels.png \
  $(OUT)/ex12_2.png $(OUT)/ex12_2_baked.png

.PHONY: all clean
all: $(ASSETS)
	@echo "samples: the textures are in $(OUT)/ ($(notdir $(ASSETS))); contact sheets: $(OUT)/*_sheet.png"

$(OUT)/src:
	mkdir -p $@

# Source textures, made here so that the repository stays small.
# An 8-bit sRGB brick-like pattern with noise, tileable.
$(OUT)/src/bricks.png: | $(OUT)/src
	oiiotool --pattern checker:width=64:height=32:color1=0.55,0.22,0.15:color2=0.62,0.3,0.2 512x512 3 \
	  --pattern noise:type=gaussian:mean=0:stddev=0.04:seed=7 512x512 3 --add -d uint8 -o $@
# A one-pixel black-and-white checker: the classic linear-light test.
$(OUT)/src/checker.png: | $(OUT)/src
	oiiotool --pattern checker:width=1:height=1:color1=1,1,1:color2=0,0,0 256x256 3 -d uint8 -o $@
# An HDR sky: a float gradient with a bright sun.
$(OUT)/src/sky.exr: | $(OUT)/src
	oiiotool --pattern constant:color=40,38,30 32x32 3 \
	  --pattern fill:top=0.2,0.35,0.9:bottom=0.9,0.9,1.0 1024x512 3 --paste +700+100 -d half -o $@
# A non-power-of-two photo-like image with alpha.
$(OUT)/src/odd.png: | $(OUT)/src
	oiiotool --pattern fill:topleft=1,0.5,0,1:topright=0,0.6,1,1:bottomleft=0.2,1,0.2,0.3:bottomright=1,1,1,1 300x170 4 -d uint8 -o $@

$(OUT)/bricks.tx: $(OUT)/src/bricks.png
	$(MIPGEN) $< -o $@ --wrap periodic -u --depfile $@.d --contact-sheet $(OUT)/bricks_sheet.png
$(OUT)/checker.tx: $(OUT)/src/checker.png
	$(MIPGEN) $< -o $@ --wrap periodic --filter box -u --depfile $@.d --contact-sheet $(OUT)/checker_sheet.png
$(OUT)/sky.exr: $(OUT)/src/sky.exr
	$(MIPGEN) $< -o $@ --swrap periodic --twrap clamp -d half -u --depfile $@.d --contact-sheet $(OUT)/sky_sheet.png
$(OUT)/odd.tx: $(OUT)/src/odd.png
	$(MIPGEN) $< -o $@ --filter lanczos3 --wrap clamp -u --depfile $@.d --contact-sheet $(OUT)/odd_sheet.png

# Bump mapping: a tiling fBm rock as a normal map (and its MIP pyramid with
# renormalised normals), Perlin's marble as a height field, and slopes.
$(OUT)/rock_normal.png: | $(OUT)/src
	$(BUMPNORMAL) --procedural fbm:freq=8:octaves=6:periodic=1:seed=3 --size 512x512 -o $@ \
	  --wrap periodic --scale 0.02 -u --depfile $@.d
$(OUT)/rock_normal.tx: $(OUT)/rock_normal.png
	$(MIPGEN) $< -o $@ --normal-map --wrap periodic -u --depfile $@.d --contact-sheet $(OUT)/rock_normal_sheet.png
$(OUT)/marble_height.exr: | $(OUT)/src
	$(BUMPNORMAL) --procedural marble:freq=4:periodic=1 --size 512x512 -o $@ --kind height -u --depfile $@.d
$(OUT)/rock_slopes.exr: | $(OUT)/src
	$(BUMPNORMAL) --procedural fbm:freq=8:octaves=6:periodic=1:seed=3 --size 512x512 -o $@ \
	  --kind slopes --mip --wrap periodic --scale 0.02 -u --depfile $@.d

# Environment maps from the HDR sky: a sphere map to look at, and a cube map.
$(OUT)/sky_sphere.png: $(OUT)/src/sky.exr
	$(SPHEREMAP) $< -o $@ --size 256 -u --depfile $@.d
$(OUT)/sky_cube.exr: $(OUT)/src/sky.exr
	$(SPHEREMAP) $< -o $@ --layout cube --size 128 -u --depfile $@.d
# And the cube back into a sphere map, seen from +x (cube maps can also come
# as six files, 'sky_%.exr', or as a cross).
$(OUT)/sky_sphere_from_cube.png: $(OUT)/sky_cube.exr
	$(CUBEMAP2SPHERE) $< -o $@ --size 256 --view 1,0,0 -u --depfile $@.d

# A scene of them (scene.json, texrender(5)): a brick floor, a brick crate
# with a normal map, a ball reflecting the sky's cube map, and the sun's
# shadow map from shadowbake (fitted to the crate and the ball: the floor
# casts no shadow); and the levels Williams' selection picked, as a heat map.
$(OUT)/scene_shadow.exr: scene.json
	$(SHADOWBAKE) $< --light sun -o $@ --size 2048 -u --depfile $@.d
$(OUT)/scene.png: scene.json $(OUT)/scene_shadow.exr $(OUT)/bricks.tx $(OUT)/rock_normal.tx $(OUT)/sky_cube.exr
	$(TEXRENDER) $< -o $@ -u --depfile $@.d
$(OUT)/scene_levels.png: scene.json $(OUT)/scene_shadow.exr $(OUT)/bricks.tx $(OUT)/rock_normal.tx $(OUT)/sky_cube.exr
	$(TEXRENDER) $< -o $@ --aov miplevel -u --depfile $@.d

# Exercise 12.2: a unit cube at (2, 2, 1), a sphere of radius 1 at
# (4, 0, 1), a spot light at (0, 4, 1) aimed at the cube. Rendered with the
# spot's shadow map, and again with the floor's baked shadow texture (a
# percentage-of-illumination texture, 12.1.2) under the spot as an area
# light of radius 0.15: soft shadows that widen away from the casters.
$(OUT)/ex12_2_spot.exr: exercise_12_2.json
	$(SHADOWBAKE) $< --light spot -o $@ --size 2048 -u --depfile $@.d
$(OUT)/ex12_2_floor_shadow.exr: exercise_12_2.json
	$(SHADOWBAKE) $< --light spot --bake-object floor -o $@ --size 1024 --light-radius 0.15 -u --depfile $@.d
$(OUT)/ex12_2_floor_shadow.tx: $(OUT)/ex12_2_floor_shadow.exr
	$(MIPGEN) $< -o $@ --data --wrap clamp --filter box -u --depfile $@.d
$(OUT)/ex12_2.png: exercise_12_2.json $(OUT)/ex12_2_spot.exr
	$(TEXRENDER) $< -o $@ -u --depfile $@.d
$(OUT)/ex12_2_baked.png: exercise_12_2_baked.json $(OUT)/ex12_2_spot.exr $(OUT)/ex12_2_floor_shadow.tx
	$(TEXRENDER) $< -o $@ -u --depfile $@.d

-include $(wildcard $(OUT)/*.d)

clean:
	rm -rf $(OUT)
