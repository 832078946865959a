# texkit samples: the complete example of an asset build. It makes the source
# textures (procedurally, or from the data in this folder), bakes them with
# every texkit tool and renders a scene for each technique of the chapter,
# everything into out/. Run it through the top-level `make demo`, or here:
#   make [-j2] [TEXKIT_BIN=../build/tools]     the assets and the renders
#   make gallery                               and ../docs/gallery/ from them
#
# How it stays correct and quick (texkit's tools were made for this):
# - Every rule writes a depfile (--depfile): the files the run read, which
#   make includes, so a render depends on what its scene names (textures,
#   maps, meshes), found by the tool rather than listed here, and an edit
#   remakes exactly what read the file edited. A first build has no
#   depfiles yet: the order-only prerequisites after `|` (what the scene
#   names under out/, taken from the scene by `named`) only order it.
# - Outputs of several files (cube faces, contact sheets, per-level files)
#   are grouped targets (&:), made by one run.
# - Outputs are written to a temporary and renamed (an interrupted or
#   failed run leaves nothing), and .DELETE_ON_ERROR covers the shell's.
# - -u skips a run whose output is up to date and sets its time, so make
#   sees it done.
# - No date from the clock: sources and assets carry SOURCE_DATE_EPOCH's
#   (else none), so two builds from the same commit are the same bytes.
# Sources: see README.md.

TEXKIT_BIN ?= ../build/tools
# RUN: a prefix for every command that makes a file, to run it elsewhere. On
# a Slurm cluster, with the rules unchanged (docs/scaling.md):
#   make -j64 RUN='srun --quiet -N1 -n1 -c2'
# make still decides what is out of date, and Slurm only where each job
# runs; each texkit tool takes its CPU share (--threads) from the job's
# SLURM_CPUS_PER_TASK. The tree must be on a filesystem every node shares,
# at the same path.
RUN ?=
GALLERY ?= ../docs/gallery
OUT := out
SRC := $(OUT)/src
export PATH := $(abspath $(TEXKIT_BIN)):$(PATH)
ifdef SOURCE_DATE_EPOCH
export SOURCE_DATE_EPOCH
endif
# The date oiiotool writes into the sources and the gallery (it would take
# the clock's), by texkit's rule: SOURCE_DATE_EPOCH's when it is set, else
# none in a PNG and the epoch in OpenEXR (where none would be the clock's).
DATETIME := $(shell date -u -d @$(or $(SOURCE_DATE_EPOCH),0) '+%Y:%m:%d %H:%M:%S')
PNG_DATE := $(if $(SOURCE_DATE_EPOCH),--attrib DateTime "$(DATETIME)",--eraseattrib DateTime)
EXR_DATE := --attrib DateTime "$(DATETIME)"

.DELETE_ON_ERROR:
.SUFFIXES:
.PHONY: all gallery clean

# The files a scene names under out/ (all made here; one face for six) and
# out/src/: the first build's order. $(call named,SCENE,OUTPUTS) leaves out
# the rule's own OUTPUTS (the cube map of a mirror, made from the scene
# without it).
named = $(SRC) $(filter-out $(2),$(subst %,+X,$(subst ",,$(shell grep -oE '"$(OUT)/[^"]+"' $(1)))))
# Six cube faces of a % pattern, and the levels of a --levels-out pattern.
faces = $(foreach f,+X -X +Y -Y +Z -Z,$(subst %,$(f),$(1)))
levels = $(foreach k,$(2),$(subst %d,$(k),$(1)))

RENDERS := $(addprefix $(OUT)/,scene.png scene_levels.png checker_plane.png checker_plane_levels.png \
  bump.png reflect_sphere.png reflect_cube.png rough_spheres.png room.png ex12_2.png ex12_2_baked.png \
  ex12_6_uv.exr ex12_6_depth.exr ex12_9.exr ex12_11_levels.exr ex12_11_levels.png leaves_plain.png \
  leaves_coverage.png)
ASSETS := $(addprefix $(OUT)/,bricks.tx checker.tx checkerboard.tx odd.tx rock_normal.tx rock_slopes.exr \
  marble_normal.tx sky_cube.exr sky_ggx.exr sky_irradiance.exr sky_sphere.exr sky_sphere.png st_sphere.exr room_sphere.png \
  scene_shadow.exr ex12_2_spot.exr ex12_2_floor_shadow.tx room_+X.exr room_lamp_+X.exr leaf.tx leaf_coverage.tx)

all: $(ASSETS) $(RENDERS)

$(SRC):
	mkdir -p $@

# ---------------------------------------------------------------- sources
# Made here, so the repository stays small. An 8-bit sRGB brick-like
# pattern with noise (tiling), a one-pixel black-and-white checker (the
# linear-light test), an 8 x 8 checkerboard, a non-power-of-two picture
# with alpha, an HDR lat-long environment (a sky with a sun, a checkered
# ground, three blocks on the horizon), and the (s, t) of a sphere map as
# its colour (red s, green t).
$(SRC)/bricks.png: | $(SRC)
	$(RUN) oiiotool --pattern checker:width=64:height=32:color1=0.55,0.22,0.15:color2=0.62,0.3,0.2 512x512 3 \
	  --pattern noise:type=gaussian:mean=0:stddev=0.04:seed=7 512x512 3 --add -d uint8 \
	  $(PNG_DATE) -o $@
$(SRC)/checker.png: | $(SRC)
	$(RUN) oiiotool --pattern checker:width=1:height=1:color1=1,1,1:color2=0,0,0 256x256 3 -d uint8 \
	  $(PNG_DATE) -o $@
$(SRC)/checkerboard.png: | $(SRC)
	$(RUN) oiiotool --pattern checker:width=32:height=32:color1=0.9,0.9,0.85:color2=0.1,0.15,0.35 256x256 3 -d uint8 \
	  $(PNG_DATE) -o $@
$(SRC)/odd.png: | $(SRC)
	$(RUN) oiiotool --pattern fill:topleft=1,0.5,0,1:topright=0,0.6,1,1:bottomleft=0.2,1,0.2,0.3:bottomright=1,1,1,1 \
	  300x170 4 -d uint8 $(PNG_DATE) -o $@
# A leaf mask (blurred noise, sharpened): alpha-tested foliage, 39% covered.
$(SRC)/leaf.png: | $(SRC)
	$(RUN) oiiotool --pattern constant:color=0.22,0.45,0.1 256x256 3 \
	  --pattern noise:type=uniform:min=0:max=1:mono=1:seed=7 256x256 1 --blur 7x7 --subc 0.5 --mulc 12 \
	  --addc 0.35 --clamp:min=0:max=1 --chappend --chnames R,G,B,A -d uint8 $(PNG_DATE) -o $@
$(SRC)/sky.exr: | $(SRC)
	$(RUN) oiiotool --pattern constant:color=40,38,30 12x12 3 \
	  --pattern fill:top=0.15,0.3,0.8:bottom=0.75,0.82,0.95 512x128 3 \
	  --pattern checker:width=16:height=8:color1=0.32,0.22,0.1:color2=0.1,0.26,0.08 512x128 3 \
	  --mosaic 1x2 --paste +350+40 \
	  --pattern constant:color=0.8,0.1,0.05 24x40 3 --swap --paste +60+88 \
	  --pattern constant:color=0.9,0.75,0.1 16x56 3 --swap --paste +200+72 \
	  --pattern constant:color=0.9,0.9,0.9 30x24 3 --swap --paste +440+104 \
	  -d half $(EXR_DATE) -o $@
$(SRC)/st.exr: | $(SRC)
	$(RUN) oiiotool --pattern fill:topleft=0,1,0:topright=1,1,0:bottomleft=0,0,0:bottomright=1,0,0 256x256 3 -d float \
	  $(EXR_DATE) -o $@
# The Utah teapot, tessellated from Newell's Bezier patches.
$(SRC)/teapot.obj: teapot.bpt teapot.awk | $(SRC)
	$(RUN) awk -v n=8 -f teapot.awk teapot.bpt >$@

# ---------------------------------------------------------------- mipgen
# MIP pyramids, with contact sheets (every level side by side) and, for
# the checkerboard, every level as a file of its own.
$(OUT)/bricks.tx $(OUT)/bricks_sheet.png &: $(SRC)/bricks.png
	$(RUN) mipgen $< -o $(OUT)/bricks.tx --wrap periodic --contact-sheet $(OUT)/bricks_sheet.png \
	  -u --depfile $(OUT)/bricks.tx.d
$(OUT)/checker.tx $(OUT)/checker_sheet.png &: $(SRC)/checker.png
	$(RUN) mipgen $< -o $(OUT)/checker.tx --wrap periodic --filter box --contact-sheet $(OUT)/checker_sheet.png \
	  -u --depfile $(OUT)/checker.tx.d
$(OUT)/checkerboard.tx $(call levels,$(OUT)/checkerboard_%d.png,0 1 2 3 4 5 6 7 8) &: $(SRC)/checkerboard.png
	$(RUN) mipgen $< -o $(OUT)/checkerboard.tx --wrap periodic --levels-out '$(OUT)/checkerboard_%d.png' \
	  -u --depfile $(OUT)/checkerboard.tx.d
$(OUT)/odd.tx $(OUT)/odd_sheet.png &: $(SRC)/odd.png
	$(RUN) mipgen $< -o $(OUT)/odd.tx --filter lanczos3 --wrap clamp --contact-sheet $(OUT)/odd_sheet.png \
	  -u --depfile $(OUT)/odd.tx.d

# The leaves' pyramid as filtered, and with every level's alpha scaled to
# keep level 0's coverage at the 0.5 cut-off of leaves_*.json's alpha test.
$(OUT)/leaf.tx: $(SRC)/leaf.png
	$(RUN) mipgen $< -o $@ --wrap periodic -u --depfile $@.d
$(OUT)/leaf_coverage.tx: $(SRC)/leaf.png
	$(RUN) mipgen $< -o $@ --wrap periodic --alpha-coverage 0.5 -u --depfile $@.d

# ---------------------------------------------------------------- bumpnormal
# A tiling fBm rock as a normal map (pyramided with renormalised normals)
# and as slopes; Perlin's marble as a height field, and its normal map.
$(OUT)/rock_normal.png: | $(SRC)
	$(RUN) bumpnormal --procedural fbm:freq=8:octaves=6:periodic=1:seed=3 --size 512x512 -o $@ \
	  --wrap periodic --scale 0.02 -u --depfile $@.d
$(OUT)/rock_normal.tx $(OUT)/rock_normal_sheet.png &: $(OUT)/rock_normal.png
	$(RUN) mipgen $< -o $(OUT)/rock_normal.tx --normal-map --wrap periodic --contact-sheet $(OUT)/rock_normal_sheet.png \
	  -u --depfile $(OUT)/rock_normal.tx.d
$(OUT)/rock_slopes.exr: | $(SRC)
	$(RUN) bumpnormal --procedural fbm:freq=8:octaves=6:periodic=1:seed=3 --size 512x512 -o $@ \
	  --kind slopes --mip --wrap periodic --scale 0.02 -u --depfile $@.d
$(OUT)/marble_height.exr: | $(SRC)
	$(RUN) bumpnormal --procedural marble:freq=4:periodic=1 --size 256x256 -o $@ --kind height -u --depfile $@.d
$(OUT)/marble_normal.tx: $(OUT)/marble_height.exr
	$(RUN) bumpnormal $< -o $@ --mip --wrap periodic --scale 0.01 -u --depfile $@.d

# ---------------------------------------------------------------- spheremap, cubemap2sphere
# The sky as a cube map (one W x 6W file), as a sphere map seen from the
# default view, and as the sphere map of the reflections' camera (looking
# along -0.7 y, -6.5 z), made from the cube. Exercise 12.9's (s, t) as a
# sphere map.
$(OUT)/sky_cube.exr: $(SRC)/sky.exr
	$(RUN) spheremap $< --input-layout latlong -o $@ --layout cube --size 128 -u --depfile $@.d
# The sky prefiltered for rough materials (issue 23): its GGX chain (level k
# at roughness k/4, to the 8 x 8 level) and its irradiance.
$(OUT)/sky_ggx.exr: $(SRC)/sky.exr
	$(RUN) spheremap $< --input-layout latlong -o $@ --layout cube --size 128 --prefilter ggx -u --depfile $@.d
$(OUT)/sky_irradiance.exr: $(SRC)/sky.exr
	$(RUN) spheremap $< --input-layout latlong -o $@ --layout cube --size 16 --prefilter lambert -u --depfile $@.d
$(OUT)/sky_sphere.png: $(SRC)/sky.exr
	$(RUN) spheremap $< --input-layout latlong -o $@ --size 256 -u --depfile $@.d
$(OUT)/sky_sphere.exr: $(OUT)/sky_cube.exr
	$(RUN) cubemap2sphere $< -o $@ --size 256 --view 0,-0.7,-6.5:0,1,0 -u --depfile $@.d
$(OUT)/st_sphere.exr: $(SRC)/st.exr
	$(RUN) spheremap $< --input-layout sphere -o $@ --size 256 -d float -u --depfile $@.d

# ---------------------------------------------------------------- shadowbake
# Shadow maps: the overview's sun (fitted to the casters), exercise 12.2's
# spot, the room's point light (six faces), and exercise 12.2's floor as a
# shadow texture under the spot as an area light of radius 0.15 (soft
# shadows that widen away from the casters), pyramided as data. A shadow
# reads the scene's geometry only: its order is the meshes'.
$(OUT)/scene_shadow.exr: scene.json | $(SRC)
	$(RUN) shadowbake $< --light sun -o $@ --size 1024 -u --depfile $@.d
$(OUT)/ex12_2_spot.exr: exercise_12_2.json | $(SRC)
	$(RUN) shadowbake $< --light spot -o $@ --size 1024 -u --depfile $@.d
$(OUT)/ex12_2_floor_shadow.exr: exercise_12_2.json | $(SRC)
	$(RUN) shadowbake $< --light spot --bake-object floor -o $@ --size 512 --map-size 1024 --light-radius 0.15 \
	  --light-samples 12 -u --depfile $@.d
$(OUT)/ex12_2_floor_shadow.tx: $(OUT)/ex12_2_floor_shadow.exr
	$(RUN) mipgen $< -o $@ --data --wrap clamp --filter box -u --depfile $@.d
$(call faces,$(OUT)/room_lamp_%.exr) &: room.json | $(SRC) $(filter %.obj,$(call named,room.json))
	$(RUN) shadowbake $< --light lamp -o '$(OUT)/room_lamp_%.exr' --size 256 -u --depfile $(OUT)/room_lamp.d

# ---------------------------------------------------------------- texrender
# A scene for each technique (texrender(5)); the order-only prerequisites
# are what each scene names. The overview: a brick floor, a crate with a
# normal map, a ball reflecting the sky's cube map, the sun's shadow; and
# the levels Williams' selection chose there, as a heat map.
$(OUT)/scene.png: scene.json | $(call named,scene.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
$(OUT)/scene_levels.png: scene.json | $(call named,scene.json)
	$(RUN) texrender $< -o $@ --aov miplevel -u --depfile $@.d
# A checkerboard receding to the horizon (12.3), and its levels.
$(OUT)/checker_plane.png: checker_plane.json | $(call named,checker_plane.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
$(OUT)/checker_plane_levels.png: checker_plane.json | $(call named,checker_plane.json)
	$(RUN) texrender $< -o $@ --aov miplevel -u --depfile $@.d
# Bump mapping (12.1.3) under a grazing light: a normal map, the same
# heights as slopes (Blinn's perturbation), and the marble's normal map.
$(OUT)/bump.png: bump.json | $(call named,bump.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
# A mirror ball and the teapot reflecting the sky: a sphere map (12.1.4)
# for this camera, and the cube map (12.1.5).
$(OUT)/reflect_sphere.png: reflect_sphere.json | $(call named,reflect_sphere.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
$(OUT)/reflect_cube.png: reflect_cube.json | $(call named,reflect_cube.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
# Five copper-brown balls from roughness 0 (the mirror) to 1 under the sky:
# its GGX chain weighted by the DFG table, and its irradiance.
$(OUT)/rough_spheres.png: rough_spheres.json | $(call named,rough_spheres.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
# 12.1.5: the cube map of the room from the ball's centre, without the ball
# (six faces), which the ball then reflects; and those faces as a sphere
# map seen from the default view.
$(call faces,$(OUT)/room_%.exr) &: room.json | $(call named,room.json,$(call faces,$(OUT)/room_%.exr))
	$(RUN) texrender $< --cubemap-at 0,0.6,0.3 --exclude ball --size 128 -o '$(OUT)/room_%.exr' -u \
	  --depfile $(OUT)/room_cube.d
$(OUT)/room.png: room.json | $(call named,room.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
$(OUT)/room_sphere.png: $(OUT)/room_+X.exr
	$(RUN) cubemap2sphere '$(OUT)/room_%.exr' -o $@ --size 256 -u --depfile $@.d
# A row of alpha-tested leaves into the distance, with each pyramid.
$(OUT)/leaves_plain.png: leaves_plain.json | $(call named,leaves_plain.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
$(OUT)/leaves_coverage.png: leaves_coverage.json | $(call named,leaves_coverage.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
# Exercise 12.2: a unit cube at (2, 2, 1), a sphere of radius 1 at (4, 0, 1)
# and a spot light at (0, 4, 1) aimed at the cube, with the spot's shadow
# map; and again with the floor's baked shadow texture (12.1.2).
$(OUT)/ex12_2.png: exercise_12_2.json | $(call named,exercise_12_2.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
$(OUT)/ex12_2_baked.png: exercise_12_2_baked.json | $(call named,exercise_12_2_baked.json)
	$(RUN) texrender $< -o $@ -u --depfile $@.d
# Exercise 12.6: the two triangles in device space, their texture
# coordinates (s, t) and their depths (the nearer wins), 16 x 16.
$(OUT)/ex12_6_uv.exr: exercise_12_6.json | $(SRC)
	$(RUN) texrender $< -o $@ --aov uv -d float -u --depfile $@.d
$(OUT)/ex12_6_depth.exr: exercise_12_6.json | $(SRC)
	$(RUN) texrender $< -o $@ --aov depth -d float -u --depfile $@.d
# Exercise 12.9: a mirror unit cube centred at z = -5, seen from the origin
# along -z, reflecting a sphere map whose colour is its own (s, t): each
# pixel shows the (s, t) its reflection looks up.
$(OUT)/ex12_9.exr: exercise_12_9.json | $(call named,exercise_12_9.json)
	$(RUN) texrender $< -o $@ -d float -u --depfile $@.d
# Exercise 12.11: a 512 x 512 texture whose pixels each cover 4 x 4 texels
# (level 2; the chapter's i = 3) and 128 x 128 texels (level 7; i = 8).
$(OUT)/ex12_11_levels.exr: exercise_12_11.json | $(call named,exercise_12_11.json)
	$(RUN) texrender $< -o $@ --aov miplevel -d float -u --depfile $@.d
$(OUT)/ex12_11_levels.png: exercise_12_11.json | $(call named,exercise_12_11.json)
	$(RUN) texrender $< -o $@ --aov miplevel -u --depfile $@.d

-include $(wildcard $(OUT)/*.d)

# ---------------------------------------------------------------- gallery
# ../docs/gallery/: what each tool made, as PNGs of 256 to 512 pixels
# (docs/gallery.md shows them with their commands). Data is shown as it
# is (normals, slopes and (s, t) as colours, depths from near black to far
# white over the range given, visibility as grey); cube maps as horizontal
# crosses (envmap.h's).
GALLERY_COPIES := scene scene_levels checker_plane checker_plane_levels bump reflect_sphere reflect_cube rough_spheres \
  room sky_sphere room_sphere
GALLERY_MADE := ex12_2 ex12_2_baked bricks_sheet checker_sheet odd_sheet rock_normal_sheet rock_normal \
  rock_slopes marble_height marble_normal sky sky_sphere_view sky_cross room_cross st_sphere \
  scene_shadow ex12_2_spot room_lamp_cross ex12_2_floor_shadow ex12_6_uv ex12_6_depth ex12_9 ex12_11_levels \
  leaves
GALLERY_FILES := $(patsubst %,$(GALLERY)/%.png,$(GALLERY_COPIES) $(GALLERY_MADE))
OIIO_OUT = $(PNG_DATE) --nosoftwareattrib -d uint8 -o $@

gallery: $(GALLERY_FILES)
$(GALLERY):
	mkdir -p $@
$(patsubst %,$(GALLERY)/%.png,$(GALLERY_COPIES)): $(GALLERY)/%.png: $(OUT)/%.png | $(GALLERY)
	cp $< $@
$(GALLERY)/ex12_2.png $(GALLERY)/ex12_2_baked.png: $(GALLERY)/%.png: $(OUT)/%.png | $(GALLERY)
	$(RUN) oiiotool $< --resize 480x300 $(OIIO_OUT)
$(patsubst %,$(GALLERY)/%.png,bricks_sheet checker_sheet odd_sheet rock_normal_sheet): \
  $(GALLERY)/%.png: $(OUT)/%.png | $(GALLERY)
	$(RUN) oiiotool $< --resize 512x0 $(OIIO_OUT)
$(GALLERY)/leaves.png: $(OUT)/leaves_plain.png $(OUT)/leaves_coverage.png | $(GALLERY)
	$(RUN) oiiotool $(OUT)/leaves_plain.png --ch R,G,B $(OUT)/leaves_coverage.png --ch R,G,B --mosaic 1x2 $(OIIO_OUT)
$(GALLERY)/rock_normal.png: $(OUT)/rock_normal.png | $(GALLERY)
	$(RUN) oiiotool $< --resize 256x256 $(OIIO_OUT)
$(GALLERY)/rock_slopes.png: $(OUT)/rock_slopes.exr | $(GALLERY)
	$(RUN) oiiotool $< --ch R=b1_dhds,G=b2_dhdt,B=0 --mulc 0.5 --addc 0.5 --resize 256x256 $(OIIO_OUT)
$(GALLERY)/marble_height.png: $(OUT)/marble_height.exr | $(GALLERY)
	$(RUN) oiiotool $< --addc 1 --mulc 0.5 $(OIIO_OUT)
$(GALLERY)/marble_normal.png: $(OUT)/marble_normal.tx | $(GALLERY)
	$(RUN) oiiotool $< --selectmip 0 $(OIIO_OUT)
$(GALLERY)/sky.png: $(SRC)/sky.exr | $(GALLERY)
	$(RUN) oiiotool $< --colorconvert linear sRGB $(OIIO_OUT)
$(GALLERY)/sky_sphere_view.png: $(OUT)/sky_sphere.exr | $(GALLERY)
	$(RUN) oiiotool $< --ch R,G,B --colorconvert linear sRGB $(OIIO_OUT)
$(GALLERY)/st_sphere.png: $(OUT)/st_sphere.exr | $(GALLERY)
	$(RUN) oiiotool $< --ch R,G,B $(OIIO_OUT)
$(GALLERY)/sky_cross.png: $(OUT)/sky_cube.exr | $(GALLERY)
	$(RUN) oiiotool --pattern constant:color=0,0,0 512x384 3 \
	  $< --ch R,G,B --cut 128x128+0+0 --swap --paste +256+128 \
	  $< --ch R,G,B --cut 128x128+0+128 --swap --paste +0+128 \
	  $< --ch R,G,B --cut 128x128+0+256 --swap --paste +128+0 \
	  $< --ch R,G,B --cut 128x128+0+384 --swap --paste +128+256 \
	  $< --ch R,G,B --cut 128x128+0+512 --swap --paste +384+128 \
	  $< --ch R,G,B --cut 128x128+0+640 --swap --paste +128+128 \
	  --colorconvert linear sRGB $(OIIO_OUT)
$(GALLERY)/room_cross.png: $(OUT)/room_+X.exr | $(GALLERY)
	$(RUN) oiiotool --pattern constant:color=0,0,0 512x384 3 \
	  $(OUT)/room_+X.exr --ch R,G,B --swap --paste +256+128 $(OUT)/room_-X.exr --ch R,G,B --swap --paste +0+128 \
	  $(OUT)/room_+Y.exr --ch R,G,B --swap --paste +128+0 $(OUT)/room_-Y.exr --ch R,G,B --swap --paste +128+256 \
	  $(OUT)/room_+Z.exr --ch R,G,B --swap --paste +384+128 $(OUT)/room_-Z.exr --ch R,G,B --swap --paste +128+128 \
	  --colorconvert linear sRGB $(OIIO_OUT)
$(GALLERY)/scene_shadow.png: $(OUT)/scene_shadow.exr | $(GALLERY)
	$(RUN) oiiotool $< --clamp:min=0.5:max=3.5 --subc 0.5 --divc 3 --resize 256x256 $(OIIO_OUT)
$(GALLERY)/ex12_2_spot.png: $(OUT)/ex12_2_spot.exr | $(GALLERY)
	$(RUN) oiiotool $< --clamp:min=0.5:max=11.5 --subc 0.5 --divc 11 --resize 256x256 $(OIIO_OUT)
$(GALLERY)/room_lamp_cross.png: $(OUT)/room_lamp_+X.exr | $(GALLERY)
	$(RUN) oiiotool --pattern constant:color=0 512x384 1 \
	  $(OUT)/room_lamp_+X.exr --resize 128x128 --swap --paste +256+128 \
	  $(OUT)/room_lamp_-X.exr --resize 128x128 --swap --paste +0+128 \
	  $(OUT)/room_lamp_+Y.exr --resize 128x128 --swap --paste +128+0 \
	  $(OUT)/room_lamp_-Y.exr --resize 128x128 --swap --paste +128+256 \
	  $(OUT)/room_lamp_+Z.exr --resize 128x128 --swap --paste +384+128 \
	  $(OUT)/room_lamp_-Z.exr --resize 128x128 --swap --paste +128+128 \
	  --clamp:min=0.4:max=4.4 --subc 0.4 --divc 4 $(OIIO_OUT)
$(GALLERY)/ex12_2_floor_shadow.png: $(OUT)/ex12_2_floor_shadow.exr | $(GALLERY)
	$(RUN) oiiotool $< --resize 256x256 $(OIIO_OUT)
$(GALLERY)/ex12_6_uv.png: $(OUT)/ex12_6_uv.exr | $(GALLERY)
	$(RUN) oiiotool $< --ch R=s,G=t,B=0 --resample 256x256 $(OIIO_OUT)
$(GALLERY)/ex12_6_depth.png: $(OUT)/ex12_6_depth.exr | $(GALLERY)
	$(RUN) oiiotool $< --clamp:min=5.1:max=5.9 --subc 5.1 --divc 0.8 --resample 256x256 $(OIIO_OUT)
$(GALLERY)/ex12_9.png: $(OUT)/ex12_9.exr | $(GALLERY)
	$(RUN) oiiotool $< --ch R,G,B --subc 0.45,0.45,0 --mulc 10,10,1 --clamp:min=0:max=1 --resize 256x256 $(OIIO_OUT)
$(GALLERY)/ex12_11_levels.png: $(OUT)/ex12_11_levels.png | $(GALLERY)
	$(RUN) oiiotool $< --resample 272x256 $(OIIO_OUT)

clean:
	rm -rf $(OUT)
