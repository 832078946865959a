// bumpnormal: a height field in (an image channel, or procedural noise), the
// assets of Blinn's bump mapping out (bump.h): a tangent-space normal map,
// maketx-layout bump slopes, or the height itself.
//
// run_bumpnormal() is the whole operation; the bumpnormal tool only parses
// its command line into BumpnormalOptions and calls it. Steps:
//   height (file channel as data, or noise.h) -> scale/invert -> derivatives
//   (kernel, wrap) -> normals | slopes | height -> one flat image, or with
//   --mip a tiled MIP texture (normals renormalised per level) -> depfile
#pragma once

#include "texkit/imaging/bump.h"
#include "texkit/core/options.h"
#include "texkit/sys/log.h"
#include "texkit/imaging/mipmap.h"
#include "texkit/imaging/noise.h"

#include <string>

namespace texkit {

enum class BumpKind { Normal, Slopes, Height };
inline constexpr Word<BumpKind> kBumpKindWords[] = {
    {BumpKind::Normal, "normal"}, {BumpKind::Slopes, "slopes"}, {BumpKind::Height, "height"}};

// Which channel of an image is the height: one of the first four, or Rec.709
// luminance of the first three (a grey image: its one channel).
enum class HeightChannel { R, G, B, A, Luminance };
inline constexpr Word<HeightChannel> kHeightChannelWords[] = {
    {HeightChannel::R, "R"}, {HeightChannel::G, "G"}, {HeightChannel::B, "B"},
    {HeightChannel::A, "A"}, {HeightChannel::Luminance, "luminance"}};

struct BumpnormalOptions {
    std::string input;        // a height image, or
    std::string procedural;   // a noise.h spec, with width x height
    int width = 0, height = 0;
    std::string output;
    BumpKind kind = BumpKind::Normal;
    HeightChannel channel = HeightChannel::Luminance;
    SlopeOptions slopes;      // kernel, wrap, scale, invert
    bool directx = false;     // flip green
    std::string datatype;     // uint8|uint16|half|float; "" = by kind
    bool mip = false;         // a tiled MIP texture instead of one image
    int tile_w = 64, tile_h = 64;
    std::string compression = "zip";
    std::string encode;       // a GPU texture's blocks (.ktx2, .dds, with --mip): bc5, ...
    CommonOptions common;

    // What shapes the output (recorded as texkit:options, compared by -u).
    std::string canonical() const;
};

struct BumpnormalResult {
    bool skipped = false;
    int width = 0, height = 0;
};

BumpnormalResult run_bumpnormal(const BumpnormalOptions& opts, const Log& log);
// What run_bumpnormal() checks before reading INPUT (--check-args).
void check_bumpnormal_options(const BumpnormalOptions& opts);

// "WIDTHxHEIGHT" (both at least 1) -> {width, height}. Throws
// UsageError("--size", ...).
LevelSize parse_size(const std::string& text);

// One channel of img as a height field (luminance: Rec.709 weights).
Image extract_height(const Image& img, HeightChannel channel, const std::string& name);

}  // namespace texkit
