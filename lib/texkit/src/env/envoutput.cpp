// Writing a cube map (envoutput.h): one file, or six face files, into a
// run's temporaries (RunOutputs), committed together with the depfile.
#include "texkit/env/envoutput.h"

#include "texkit/env/envmap.h"
#include "texkit/io/imageio.h"

#include <memory>

namespace texkit {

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
