// Writing a cube map (envoutput.h): one file, or six face files, into a
// run's temporaries (RunOutputs), committed together with the depfile.
#include "texkit/env/envoutput.h"

#include "texkit/env/envmap.h"
#include "texkit/io/imageio.h"

#include <memory>

namespace texkit {

namespace {

// Rows [y0, y0 + height) of another source: one cube face of the N x 6N rows.
class RowsWindow final : public RowSource {
public:
    RowsWindow(const RowSource& src, int y0, int height) : src_(src), y0_(y0), height_(height) {}
    int width() const override { return src_.width(); }
    int height() const override { return height_; }
    int nchannels() const override { return src_.nchannels(); }
    int alpha_channel() const override { return src_.alpha_channel(); }
    const std::vector<std::string>& channelnames() const override { return src_.channelnames(); }
    const float* row(int y, std::vector<float>& scratch) const override {
        return src_.row(y0_ + y, scratch);
    }
    void done_before(int y, Consumer who) const override { src_.done_before(y0_ + y, who); }

private:
    const RowSource& src_;
    int y0_, height_;
};

}  // namespace

void write_cube(const Image& cube, const std::string& output, const ColorConfig& config,
                TypeDesc type, const std::string& colorspace, ParamValueList attrs,
                RunOutputs& out, int threads) {
    write_cube(ImageRows(cube), output, config, type, colorspace, std::move(attrs), out, threads);
}

void write_cube(const RowSource& cube, const std::string& output, const ColorConfig& config,
                TypeDesc type, const std::string& colorspace, ParamValueList attrs,
                RunOutputs& out, int threads) {
    const int n = cube.width();
    attrs.attribute("wrapmodes", "clamp,clamp");
    attrs.attribute("texkit:envmap", "cube");
    if (!is_face_pattern(output)) {
        attrs.attribute("textureformat", "CubeFace Environment");
        write_flat(out.open(output).temp_path(), output, cube, config, type, colorspace, false, attrs, threads);
        return;
    }
    // One face a file: the face's rows of the N x 6N image.
    const std::vector<std::string> names = cube_face_files(output);
    attrs.attribute("textureformat", "Plain Texture");
    for (size_t f = 0; f < 6; ++f) {
        attrs.attribute("texkit:face", word_of(kCubeFaceWords, CubeFace(f)));
        write_flat(out.open(names[f]).temp_path(), names[f], RowsWindow(cube, int(f) * n, n), config,
                   type, colorspace, false, attrs, threads);
    }
}

}  // namespace texkit
