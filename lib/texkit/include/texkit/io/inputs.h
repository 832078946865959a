// A run's input, decided once (issue 22), as RunOutputs decides its
// outputs. What every tool settled in several places before, one object
// holds: the file (standard input is the file pipes.h spooled it to by the
// time a run opens it), its header read once and checked against the
// limits before any pixel, the kind it records (assetkind.h), its subimages
// and its date, and its reader: every read of its pixels takes the same
// ReadOptions (linear or data, the colour space it is in, the limits, the
// threads), through whichever of the readers the run wants.
//
//   const RunInput in(o.input, ro);              // missing, no image, over the limits: throws
//   if (in.kind().kind == AssetKind::ShadowMap)  // what it records itself to be
//       throw Error(in.path(), "...");
//   Image level0 = in.image(config, &info);      // or codes(), stream(), pyramid()
//   add_datetime(attrs, o.output, in.datetime());
#pragma once

#include "texkit/imaging/color.h"
#include "texkit/io/assetkind.h"
#include "texkit/io/imageio.h"

#include "texkit/core/spec.h"

#include <memory>
#include <string>

namespace texkit {

class RunInput {
public:
    // Opens path (refused by kind first: a folder, a FIFO, an empty file; a
    // TIFF's structure checked), reads the header of subimage ro.subimage
    // with the texkit attributes a TIFF's description carries (as
    // read_spec()), counts the file's subimages and checks the header
    // against ro.limits. Throws Error(path, ...) with the words read_image()
    // would use.
    RunInput(std::string path, ReadOptions ro);

    const std::string& path() const { return path_; }
    const ImageSpec& spec() const { return spec_; }
    const ReadOptions& read_options() const { return ro_; }
    int subimages() const { return subimages_; }

    // What the file records itself to be (recorded_kind()), and the warning
    // when that is not use ("" when it is, or records nothing:
    // kind_contradiction()).
    const RecordedKind& kind() const { return kind_; }
    std::string contradiction(AssetKind use) const;

    // The DateTime the file records ("" for none): what its outputs carry
    // (add_datetime()), so that they are dated by their source, never by the
    // clock.
    std::string datetime() const { return spec_.get_string_attribute("DateTime"); }

    // The readers (imageio.h), each with read_options(): level 0 as linear
    // floats; level 0 in its 8/16-bit codes, or null when it is no such
    // scanline image (then image()); the same decoded band by band as it is
    // consumed; every MIP level. Each throws Error(path, ...).
    Image image(const ColorConfig& config, SourceInfo* info = nullptr) const;
    std::unique_ptr<SourceCodes> codes(const ColorConfig& config, SourceInfo* info) const;
    std::unique_ptr<SourceCodes> stream(const ColorConfig& config, SourceInfo* info, int band_rows) const;
    Pyramid pyramid(const ColorConfig& config) const;

private:
    std::string path_;
    ReadOptions ro_;
    ImageSpec spec_;
    int subimages_ = 1;
    RecordedKind kind_;
};

}  // namespace texkit
