// Colour management through OpenColorIO.
//
// Pixels in memory are linear ("linear" in the bundled config: Rec.709
// primaries, scene-referred). Files are converted at the boundary: to linear
// after reading, back to the file's space before writing. Data images
// (heights, normals, masks, depth) are never converted.
//
// The config is, in order: the --colorconfig file, $OCIO, or texkit's bundled
// default (config_text()), which defines
//     linear   (aliases: lin_rec709, lin_srgb; role scene_linear)
//     sRGB     (aliases: srgb_texture, sRGB - Texture)
//     Rec709   (Rec. ITU-R BT.709 OETF)
//     Gamma2.2 (pure power)
//     raw      (aliases: none, non-color; role data): no conversion
// so that the names OpenImageIO writes in oiio:ColorSpace all resolve.
#pragma once

#include "texkit/core/image.h"

#include <memory>
#include <string>
#include <vector>

namespace texkit {

// Which channels are colour (converted and, with alpha, premultiplied): the
// first three, or the one grey channel of a 1- or 2-channel image; never the
// alpha channel; channels after the third are data.
inline bool is_colour_channel(int c, int nchannels, int alpha) {
    if (c == alpha)
        return false;
    return nchannels >= 3 ? c < 3 : c == 0;
}

class ColorConfig {
public:
    // path: a config file; empty means $OCIO (unless use_env is false), or
    // the bundled default. Tools that only read data use the bundled one, so
    // a broken $OCIO cannot stop them.
    explicit ColorConfig(const std::string& path = "", bool use_env = true);
    ~ColorConfig();
    ColorConfig(const ColorConfig&) = delete;
    ColorConfig& operator=(const ColorConfig&) = delete;

    // Where the config came from: a path, or "built-in".
    const std::string& source() const;
    // The canonical name of a colour space, or "" when the config lacks it.
    std::string resolve(const std::string& name) const;
    // The names of the config's colour spaces, in its order; with aliases,
    // their aliases too (for suggestions: "sRBG" -> "sRGB").
    std::vector<std::string> names(bool aliases) const;
    // The canonical name of the linear working space (role scene_linear).
    std::string linear() const;
    // The colour space of the config's default display and view (for
    // pictures in 8- and 16-bit files: the built-in config's sRGB display,
    // Standard view, is sRGB), or "" when that view is not a plain colour
    // space (a view transform).
    std::string default_view_colorspace() const;
    // Identifies the config's content (OCIO's cache ID), for provenance.
    std::string cache_id() const;
    // True for names that mean "no conversion" (raw, data, ...).
    bool is_data(const std::string& name) const;

    // Converts the colour channels (the first three, or the one grey channel,
    // never alpha) of img in place. With unpremult, colour is divided by alpha
    // before and multiplied after. Throws Error naming a missing space.
    void convert(Image& img, const std::string& from, const std::string& to,
                 bool unpremult, int threads = 0) const;

    // Table of n entries: out[k] = transform(k / (n - 1)) through from->to,
    // for integer inputs (n = 256 or 65536). Built by OCIO, so exact.
    std::vector<float> table(const std::string& from, const std::string& to,
                             int n) const;

    // The OCIO processor from -> to applied to n float values spaced by
    // float bit pattern (see Encoder); exposed for Encoder.
    void apply_rgb(const std::string& from, const std::string& to, float* rgb, long n) const;

    // The bundled default config, as OCIO text.
    static const char* config_text();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Linear float -> integer codes of an output colour space, for 8- and 16-bit
// files. The encoding curve is tabulated by OCIO once, at every 2^12-th float
// bit pattern over [0, 256], and interpolated linearly in between: relative
// spacing 2^-11, so the table differs from OCIO's own float result by about
// 1e-8 (far below half a 16-bit code), and an 8- or 16-bit sRGB input comes
// back to its own codes exactly. Per channel it is one table lookup instead of
// a powf, which is what makes writing 8-bit sRGB levels cheap.
//
// Alpha: colour in memory is premultiplied; the file gets the associated
// convention of TIFF and OpenEXR, code = round(max * a * encode(c / a)), or
// with unassociated true (PNG), round(max * encode(c / a)).
class Encoder {
public:
    // to: the file's colour space; "" or a data space: no conversion.
    // The config must outlive the Encoder (its table is filled as values
    // come, through the config).
    Encoder(const ColorConfig& config, const std::string& to);
    ~Encoder();
    float encode(float linear) const;  // one colour value (thread-safe)
    // Converts n pixels of nc channels (alpha at index a, or -1) to codes
    // 0..maxcode (255 or 65535) of type T.
    template <typename T>
    void to_codes(const float* src, T* dst, size_t npixels, int nc, int a, bool unassociated,
                  float maxcode) const;
    bool identity() const { return identity_; }

private:
    struct Table;
    std::shared_ptr<Table> table_;
    bool identity_ = true;
};

}  // namespace texkit
