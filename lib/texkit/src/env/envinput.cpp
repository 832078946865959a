#include "texkit/env/envinput.h"

#include "texkit/io/assetkind.h"
#include "texkit/io/inputs.h"

#include "texkit/core/error.h"
#include "texkit/sys/files.h"

#include <OpenEXR/ImfEnvmapAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMultiPartInputFile.h>

#include <algorithm>
#include <cmath>

namespace texkit {

namespace {

// OpenEXR's own envmap attribute, read from the header: it is the one
// exrenvmap sets, and it must win over a textureformat string that a
// converter copied from its input's header (exrenvmap copies every
// attribute). Returns false when there is none or the file is not OpenEXR.
bool exr_envmap(const std::string& path, EnvForm& form) {
    if (!has_extension(path, {"exr"}))
        return false;
    try {
        Imf::MultiPartInputFile in(path.c_str());
        const auto* a = in.header(0).findTypedAttribute<Imf::EnvmapAttribute>("envmap");
        if (!a)
            return false;
        form = a->value() == Imf::ENVMAP_CUBE ? EnvForm::Cube : EnvForm::LatLong;
        return true;
    } catch (const std::exception&) {
        return false;  // the reader proper says what is wrong with the file
    }
}

}  // namespace

DetectedForm detect_form(const ImageSpec& spec, const std::string& path) {
    EnvForm form;
    if (exr_envmap(path, form))
        return {form, ""};
    const std::string tf = spec.get_string_attribute("textureformat");
    if (tf == "LatLong Environment")
        return {EnvForm::LatLong, ""};
    if (tf == "CubeFace Environment")
        return {EnvForm::Cube, ""};
    const std::string k = spec.get_string_attribute("texkit:envmap");
    if (k == "sphere")
        return {EnvForm::Sphere, ""};
    const int64_t w = spec.width, h = spec.height;
    if (w == 2 * h)
        return {EnvForm::LatLong, "2:1"};
    if (h == 6 * w)
        return {EnvForm::Cube, "1:6"};
    if (3 * w == 4 * h && w % 4 == 0)
        return {EnvForm::HorizontalCross, "4:3"};
    if (4 * w == 3 * h && w % 3 == 0)
        return {EnvForm::VerticalCross, "3:4"};
    if (w == h)
        return {EnvForm::Sphere, "1:1"};
    throw Error(path, "is " + std::to_string(w) + "x" + std::to_string(h) +
                          ": not 2:1 (lat-long), 1:6 (cube), 4:3 or 3:4 (cross) or 1:1 "
                          "(sphere), and no envmap attribute says; name it with --input-layout");
}

namespace {

std::string form_words(EnvForm form) {
    switch (form) {
    case EnvForm::LatLong: return "a lat-long map";
    case EnvForm::Sphere: return "a sphere map";
    case EnvForm::Cube: return "a cube map";
    case EnvForm::HorizontalCross: return "a horizontal cross";
    case EnvForm::VerticalCross: return "a vertical cross";
    }
    return "";
}

// Whether every texel that passes inside(x, y) has the same value (within
// 1/255): the empty parts of a cross or a sphere map are one colour.
template <class Inside>
bool uniform_where(const Image& img, Inside inside) {
    const float* first = nullptr;
    const int nc = img.nchannels;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            if (!inside(x, y))
                continue;
            const float* p = img.at(x, y);
            if (!first)
                first = p;
            for (int c = 0; c < nc; ++c)
                if (!(std::abs(p[c] - first[c]) <= 1.0f / 255))
                    return false;
        }
    return true;
}

// Whether the parts a form leaves empty are empty: a cross's cells that
// hold no face, a sphere map's corners outside the disc (with a margin of
// two texels for the rim's filtering).
bool empty_parts_are_empty(const Image& img, EnvForm form) {
    if (form == EnvForm::HorizontalCross || form == EnvForm::VerticalCross) {
        const CrossLayout layout = form == EnvForm::HorizontalCross ? CrossLayout::Horizontal : CrossLayout::Vertical;
        const int n = img.width / cross_columns(layout);
        bool used[4][4] = {};
        for (const auto& f : kCubeFaceWords) {
            const CrossCell c = cross_cell(layout, f.value);
            used[c.row][c.column] = true;
        }
        return uniform_where(img, [&](int x, int y) { return n > 0 && !used[y / n][x / n]; });
    }
    if (form == EnvForm::Sphere) {
        const double r = img.width / 2.0, margin = r + 2;
        return uniform_where(img, [&](int x, int y) { return std::hypot(x + 0.5 - r, y + 0.5 - r) > margin; });
    }
    return true;
}

// The one warning of a guessed form, or of a recorded kind or layout that
// is not what the file is read as.
void warn_about_form(const RunInput& file, const std::string& form_word, const DetectedForm& detected,
                     const std::string& hint, EnvironmentInput& env) {
    const std::string& input = file.path();
    const std::string kind = file.contradiction(AssetKind::Environment);
    const std::string words = form_words(env.form);
    if (!kind.empty()) {
        env.warnings.push_back(kind + " (read as " + words + ")");
        return;
    }
    const std::string recorded = file.spec().get_string_attribute("texkit:envmap");
    if (!form_word.empty() && !recorded.empty() && recorded != (env.form == EnvForm::LatLong ? "latlong"
                                                                : env.form == EnvForm::Sphere ? "sphere"
                                                                                               : "cube")) {
        env.warnings.push_back(input + ": records texkit:envmap=" + recorded + ", read as " + words +
                               " (--input-layout)");
        return;
    }
    if (detected.guessed_from.empty())
        return;
    std::string w = input + ": taken as " + words + " from its " + detected.guessed_from + " shape";
    if (!empty_parts_are_empty(env.image, env.form))
        w += env.form == EnvForm::Sphere ? ", but its corners outside the disc are not empty: a texture?"
                                         : ", but its cells outside the cross are not empty: a picture?";
    env.warnings.push_back(w + " (no attribute says; " + hint + ")");
}

}  // namespace

namespace {

// Copies face f between a cube image (N x 6N) and a cross, either way.
void move_face(const Image& from, Image& to, CrossLayout layout, CubeFace f, bool to_cross) {
    const int n = to_cross ? from.width : to.width;
    const int nc = from.nchannels;
    const CrossCell cell = cross_cell(layout, f);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const int cx = cell.turned ? n - 1 - x : x, cy = cell.turned ? n - 1 - y : y;
            const int crossx = cell.column * n + cx, crossy = cell.row * n + cy;
            const int cubey = int(f) * n + y;
            const float* src = to_cross ? from.at(x, cubey) : from.at(crossx, crossy);
            float* dst = to_cross ? to.at(crossx, crossy) : to.at(x, cubey);
            std::copy(src, src + nc, dst);
        }
}

Image shaped_like(const Image& img, int w, int h) {
    Image out(w, h, img.nchannels);
    out.channelnames = img.channelnames;
    out.alpha_channel = img.alpha_channel;
    return out;
}

}  // namespace

namespace {

// An environment is colour: an alpha channel is dropped. A sphere map's
// alpha is its disc coverage (spheremap writes colour premultiplied by it),
// so the colour is divided by it first; any other alpha leaves the colour
// as it is over black.
void drop_alpha(Image& img, bool unpremultiply) {
    const int a = img.alpha_channel, nc = img.nchannels;
    if (a < 0 || nc < 2)
        return;
    Image out(img.width, img.height, nc - 1);
    for (size_t i = 0; i < img.npixels(); ++i) {
        const float* p = &img.pixels[i * size_t(nc)];
        float* q = &out.pixels[i * size_t(nc - 1)];
        const float alpha = p[a];
        for (int c = 0, k = 0; c < nc; ++c) {
            if (c == a)
                continue;
            q[k++] = unpremultiply ? (alpha > 0 ? p[c] / alpha : 0.0f) : p[c];
        }
    }
    if (unpremultiply) {
        // Outside a sphere map's disc there is nothing, but filters and
        // lookups near the rim reach there: fill it with the rim's mean
        // colour (the whole rim is one direction, straight behind), so that
        // reflections at silhouettes do not darken.
        std::vector<double> mean(size_t(nc - 1), 0.0);
        size_t rim = 0;
        for (size_t i = 0; i < img.npixels(); ++i) {
            const float alpha = img.pixels[i * size_t(nc) + size_t(a)];
            if (alpha > 0 && alpha < 1) {
                ++rim;
                for (int k = 0; k < nc - 1; ++k)
                    mean[size_t(k)] += out.pixels[i * size_t(nc - 1) + size_t(k)];
            }
        }
        if (rim)
            for (size_t i = 0; i < img.npixels(); ++i)
                if (!(img.pixels[i * size_t(nc) + size_t(a)] > 0))
                    for (int k = 0; k < nc - 1; ++k)
                        out.pixels[i * size_t(nc - 1) + size_t(k)] = float(mean[size_t(k)] / double(rim));
    }
    for (int c = 0; c < nc; ++c)
        if (c != a && c < int(img.channelnames.size()))
            out.channelnames.push_back(img.channelnames[size_t(c)]);
    if (out.channelnames.size() != size_t(nc - 1))
        out.channelnames = default_channel_names(nc - 1);
    out.alpha_channel = -1;
    img = std::move(out);
}

}  // namespace

Image cube_from_cross(const Image& cross, CrossLayout layout) {
    const int cols = cross_columns(layout), rows = cross_rows(layout);
    const int n = cross.width / cols;
    if (n < 1 || cross.width != cols * n || cross.height != rows * n)
        throw Error("", "a " + std::string(layout == CrossLayout::Horizontal ? "horizontal" : "vertical") +
                            " cross is " + std::to_string(cols) + "N x " + std::to_string(rows) +
                            "N pixels, this one is " + std::to_string(cross.width) + "x" +
                            std::to_string(cross.height));
    Image cube = shaped_like(cross, n, 6 * n);
    for (const auto& w : kCubeFaceWords)
        move_face(cross, cube, layout, w.value, false);
    return cube;
}

Image cross_from_cube(const Image& cube, CrossLayout layout) {
    const int n = cube.width;
    if (cube.height != 6 * n)
        throw Error("", "a cube map is W x 6W");
    Image cross = shaped_like(cube, cross_columns(layout) * n, cross_rows(layout) * n);
    for (const auto& w : kCubeFaceWords)
        move_face(cube, cross, layout, w.value, true);
    return cross;
}

namespace {

// The six faces a % pattern names, each square, all alike: the odd one out
// is the one named (the size and channel count most faces have is taken as
// meant). datetime: what the first face records, which speaks for all.
std::vector<Image> read_faces(const std::vector<std::string>& files, const ColorConfig& config,
                              const ReadOptions& ro, std::string& datetime) {
    std::vector<Image> faces;
    for (size_t f = 0; f < 6; ++f) {
        const std::string& file = files[f];
        const RunInput in(file, ro);
        faces.push_back(in.image(config));
        if (f == 0)
            datetime = in.datetime();
        const Image& face = faces.back();
        if (face.width != face.height)
            throw Error(file, "is " + std::to_string(face.width) + "x" + std::to_string(face.height) +
                                  ": a cube face must be square");
    }
    auto shape = [](const Image& f) { return std::make_pair(f.width, f.nchannels); };
    std::pair<int, int> common = shape(faces[0]);
    int best = 0;
    for (const Image& f : faces) {
        const int votes = int(std::count_if(faces.begin(), faces.end(),
                                            [&](const Image& g) { return shape(g) == shape(f); }));
        if (votes > best)
            best = votes, common = shape(f);
    }
    for (size_t f = 0; f < 6; ++f)
        if (shape(faces[f]) != common)
            throw Error(files[f], "is " + std::to_string(faces[f].width) + "x" +
                                      std::to_string(faces[f].height) + " with " +
                                      std::to_string(faces[f].nchannels) +
                                      " channel(s); the other faces are " +
                                      std::to_string(common.first) + "x" +
                                      std::to_string(common.first) + " with " +
                                      std::to_string(common.second) +
                                      ": all six must be alike");
    return faces;
}

// A cube map of six face files (input is their % pattern).
EnvironmentInput read_face_files(const std::string& input, const std::string& form_word,
                                 const ColorConfig& config, const ReadOptions& ro) {
    EnvironmentInput env;
    if (!form_word.empty() && form_word != "cube")
        throw UsageError("--input-layout", "a % pattern names six cube faces, not a " + form_word);
    env.files = cube_face_files(input);
    const std::vector<Image> faces = read_faces(env.files, config, ro, env.datetime);
    const int n = faces[0].width;
    env.image = shaped_like(faces[0], n, 6 * n);
    for (size_t f = 0; f < 6; ++f)
        std::copy(faces[f].pixels.begin(), faces[f].pixels.end(),
                  env.image.row(int(f) * n));
    env.layout = EnvLayout::Cube;
    env.form = EnvForm::Cube;
    drop_alpha(env.image, false);
    return env;
}

// cubemap2sphere's refusal of a lat-long or sphere map (form): one face of
// six, a shape that was guessed, or a form an attribute says.
[[noreturn]] void refuse_not_cube(const std::string& input, const ImageSpec& spec, const DetectedForm& detected,
                                  EnvForm form) {
    // One face of six, named as exrenvmap names them?
    for (const auto& w : kCubeFaceWords) {
        const auto at = input.rfind(w.word);
        if (at != std::string::npos) {
            std::string pattern = input;
            pattern.replace(at, 2, "%");
            throw Error(input, "is one face; name all six with a % pattern, e.g. '" + pattern + "'");
        }
    }
    if (!detected.guessed_from.empty())
        throw Error(input, "is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " (" +
                               detected.guessed_from + ", " + form_words(form) +
                               "'s shape), and no attribute says it is a cube map (spheremap takes it; if it is "
                               "a cube map, name the form with --input-layout)");
    throw Error(input, "is " + form_words(form) +
                           ", not a cube map (spheremap takes it; or name the form "
                           "with --input-layout)");
}

// The layout env.form is read in: a sphere map square, a cube W x 6W, a
// cross made a cube; a mismatch names input.
void settle_layout(const std::string& input, EnvironmentInput& env) {
    try {
        switch (env.form) {
        case EnvForm::LatLong: env.layout = EnvLayout::LatLong; break;
        case EnvForm::Sphere:
            if (env.image.width != env.image.height)
                throw Error("", "a sphere map is square, this image is " +
                                    std::to_string(env.image.width) + "x" +
                                    std::to_string(env.image.height));
            env.layout = EnvLayout::Sphere;
            break;
        case EnvForm::Cube:
            if (env.image.height != 6 * env.image.width)
                throw Error("", "a cube map is W x 6W, this image is " +
                                    std::to_string(env.image.width) + "x" +
                                    std::to_string(env.image.height));
            env.layout = EnvLayout::Cube;
            break;
        case EnvForm::HorizontalCross:
        case EnvForm::VerticalCross:
            env.image = cube_from_cross(env.image, env.form == EnvForm::HorizontalCross
                                                       ? CrossLayout::Horizontal
                                                       : CrossLayout::Vertical);
            env.layout = EnvLayout::Cube;
            break;
        }
    } catch (const UsageError&) {
        throw;
    } catch (const Error& e) {
        throw Error(input, e.what());
    }
}

}  // namespace

EnvironmentInput read_environment(const std::string& input, const std::string& form_word,
                                  bool cube_only, const ColorConfig& config,
                                  const ReadOptions& ro, const std::string& layout_hint) {
    if (is_face_pattern(input))
        return read_face_files(input, form_word, config, ro);
    const RunInput file(input, ro);
    EnvironmentInput env;
    env.files = {input};
    env.image = file.image(config);
    env.datetime = file.datetime();
    const ImageSpec& spec = file.spec();
    const DetectedForm detected = form_word.empty() ? detect_form(spec, input)
                                                    : DetectedForm{parse_word(kEnvFormWords, form_word, "--input-layout"), ""};
    env.form = detected.form;
    warn_about_form(file, form_word, detected, layout_hint, env);
    if (env.form == EnvForm::Sphere)
        env.view = spec.get_string_attribute("texkit:view");
    if (cube_only && (env.form == EnvForm::LatLong || env.form == EnvForm::Sphere))
        refuse_not_cube(input, spec, detected, env.form);
    settle_layout(input, env);
    drop_alpha(env.image, env.layout == EnvLayout::Sphere);
    return env;
}

}  // namespace texkit
