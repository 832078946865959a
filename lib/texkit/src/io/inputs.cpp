#include "texkit/io/inputs.h"

#include "inputcheck.h"
#include "openinput.h"
#include "quietstderr.h"

#include "texkit/core/error.h"
#include "texkit/io/codecs.h"

namespace texkit {

RunInput::RunInput(std::string path, ReadOptions ro) : path_(std::move(path)), ro_(std::move(ro)) {
    // The checks and the header of open_input(), in its order, so that a bad
    // file fails here in the words its read would use.
    imageio::check_input_file(path_, ro_.limits);
    imageio::QuietStderr quiet;
    const std::unique_ptr<ImageInput> in = open_image_input(path_, false);
    if (ro_.subimage > 0 && !in->seek_subimage(ro_.subimage, 0))
        throw Error(path_, "has no subimage " + std::to_string(ro_.subimage));
    spec_ = in->spec();
    imageio::merge_description_attributes(spec_);
    imageio::check_limits(path_, spec_, ro_.limits);
    while (in->seek_subimage(subimages_, 0))
        ++subimages_;
    kind_ = recorded_kind(spec_);
}

std::string RunInput::contradiction(AssetKind use) const { return kind_contradiction(path_, spec_, use); }

Image RunInput::image(const ColorConfig& config, SourceInfo* info) const {
    return read_image(path_, config, ro_, info);
}

std::unique_ptr<SourceCodes> RunInput::codes(const ColorConfig& config, SourceInfo* info) const {
    return SourceCodes::read(path_, config, ro_, info);
}

std::unique_ptr<SourceCodes> RunInput::stream(const ColorConfig& config, SourceInfo* info,
                                              int band_rows) const {
    return SourceCodes::stream(path_, config, ro_, info, band_rows);
}

Pyramid RunInput::pyramid(const ColorConfig& config) const { return read_pyramid(path_, config, ro_); }

}  // namespace texkit
