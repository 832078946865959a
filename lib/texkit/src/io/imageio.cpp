// Reading: a file's header and colour space (open_input), level 0 or every
// MIP level of a subimage as linear premultiplied floats, the count of its
// subimages; and QuietStderr, which keeps the codecs quiet meanwhile.
// SourceCodes (sourcecodes.cpp, decoder.cpp) keeps 8- and 16-bit images in
// their codes instead.
#include "texkit/io/imageio.h"

#include "inputcheck.h"
#include "openinput.h"
#include "quietstderr.h"

#include "texkit/core/error.h"
#include "texkit/core/strutil.h"
#include "texkit/io/codecs.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace texkit {

namespace imageio {

QuietStderr::QuietStderr() {
    std::lock_guard<std::mutex> lock(mutex());
    if (depth()++ > 0)
        return;
    std::fflush(stderr);
    saved() = ::dup(2);
    int devnull = ::open("/dev/null", O_WRONLY);
    if (saved() >= 0 && devnull >= 0)
        ::dup2(devnull, 2);
    if (devnull >= 0)
        ::close(devnull);
}

QuietStderr::~QuietStderr() {
    std::lock_guard<std::mutex> lock(mutex());
    if (--depth() > 0 || saved() < 0)
        return;
    ::dup2(saved(), 2);
    ::close(saved());
    saved() = -1;
}

std::mutex& QuietStderr::mutex() {
    static std::mutex m;
    return m;
}

int& QuietStderr::depth() {
    static int d = 0;
    return d;
}

int& QuietStderr::saved() {
    static int fd = -1;
    return fd;
}

}  // namespace imageio

using imageio::check_input_file;
using imageio::check_limits;
using imageio::OpenedInput;
using imageio::QuietStderr;

namespace {

// NaN and Inf pixels, unless the caller takes them (ReadOptions::allow_nonfinite).
void refuse_nonfinite(const std::string& path, const Image& img, const ReadOptions& opts, int level = 0) {
    if (opts.allow_nonfinite)
        return;
    const NonFinite bad = find_nonfinite(img);
    if (bad.count)
        throw Error(path, "has " + std::to_string(bad.count) + " NaN or infinite value(s), the first at pixel (" +
                              std::to_string(bad.x) + ", " + std::to_string(bad.y) + ") channel " +
                              std::to_string(bad.c) + (level ? " of MIP level " + std::to_string(level) : "") +
                              "; repair them first (mipgen --fixnan black|box3, oiiotool --fixnan)");
}

}  // namespace

namespace imageio {

void merge_description_attributes(ImageSpec& spec) {
    const std::string desc = spec.get_string_attribute("ImageDescription");
    size_t pos = 0;
    while (pos < desc.size()) {
        size_t end = desc.find('\n', pos);
        if (end == std::string::npos)
            end = desc.size();
        const std::string line = desc.substr(pos, end - pos);
        const size_t eq = line.find('=');
        if (starts_with(line, "texkit:") && eq != std::string::npos &&
            !spec.extra_attribs.contains(line.substr(0, eq)))
            spec.attribute(line.substr(0, eq), line.substr(eq + 1));
        pos = end + 1;
    }
}

}  // namespace imageio

using imageio::merge_description_attributes;

std::string file_colorspace(const ImageSpec& spec, const ColorConfig& config) {
    // texkit's own record first: OpenEXR files read back as "Linear"
    // whatever OpenImageIO was told, and TIFF keeps only sRGB.
    std::string cs = spec.get_string_attribute("texkit:colorspace");
    if (cs.empty())
        cs = spec.get_string_attribute("oiio:ColorSpace");
    if (!cs.empty()) {
        std::string r = config.resolve(cs);
        return r.empty() ? cs : r;  // unresolved names are reported by the caller
    }
    if (spec.format.is_floating_point())
        return config.linear();
    return config.resolve("sRGB");
}

bool converts_colour(const ColorConfig& config, const std::string& colorspace, bool data) {
    return !data && !colorspace.empty() && !config.is_data(colorspace) && colorspace != config.linear();
}

ImageSpec read_spec(const std::string& path, int subimage) {
    check_input_file(path);
    QuietStderr quiet;
    auto in = open_image_input(path, false);
    if (subimage > 0 && !in->seek_subimage(subimage, 0))
        throw Error(path, "has no subimage " + std::to_string(subimage));
    ImageSpec spec = in->spec();
    merge_description_attributes(spec);
    return spec;
}

namespace imageio {

OpenedInput open_input(const std::string& path, const ColorConfig& config,
                       const ReadOptions& opts) {
    check_input_file(path, opts.limits);
    OpenedInput r;
    r.in = open_image_input(path, true);  // unassociated: convert colour before premultiplying
    if (opts.subimage > 0 && !r.in->seek_subimage(opts.subimage, 0))
        throw Error(path, "has no subimage " + std::to_string(opts.subimage));
    r.spec = r.in->spec();
    merge_description_attributes(r.spec);
    check_limits(path, r.spec, opts.limits);
    if (!opts.data) {
        if (!opts.colorspace.empty()) {
            r.from = config.resolve(opts.colorspace);
            if (r.from.empty())
                throw UsageError("--colorspace", "'" + opts.colorspace +
                                                     "' is not a colour space of the OCIO config (" +
                                                     config.source() + ")");
        } else {
            r.from = file_colorspace(r.spec, config);
            if (config.resolve(r.from).empty())
                throw Error(path, "its colour space '" + r.from +
                                      "' is not in the OCIO config; say what it is with "
                                      "--colorspace NAME");
        }
        if (config.is_data(r.from))
            r.from.clear();  // (SourceInfo::colorspace is "" for data)
        r.convert = converts_colour(config, r.from, false);
    }
    r.unassociated = r.spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
    // Data (heights, normals, masks) is filtered channel by channel, never
    // premultiplied: its fourth channel is just another number.
    if (opts.data)
        r.spec.alpha_channel = -1;
    return r;
}

void fill_info(OpenedInput& r, SourceInfo* info) {
    if (!info)
        return;
    info->format = r.in->format_name();
    info->type = r.spec.format;
    info->colorspace = r.from;
    info->width = r.spec.width;
    info->height = r.spec.height;
    info->nchannels = r.spec.nchannels;
    int levels = 1;
    while (r.in->seek_subimage(0, levels))
        ++levels;
    info->nlevels = levels;
}

}  // namespace imageio

using imageio::fill_info;
using imageio::open_input;

Image read_image(const std::string& path, const ColorConfig& config,
                 const ReadOptions& opts, SourceInfo* info) {
    if (opts.subimage == 0)
        if (auto codes = SourceCodes::read(path, config, opts, info))
            return codes->to_image(opts.threads);
    QuietStderr quiet;
    OpenedInput r = open_input(path, config, opts);
    const ImageSpec& spec = r.spec;
    Image img(spec.width, spec.height, spec.nchannels);
    img.channelnames = spec.channelnames;
    img.alpha_channel = spec.alpha_channel;
    if (!r.in->read_image(opts.subimage, 0, 0, spec.nchannels, TypeFloat, img.pixels.data()))
        throw Error(path, "cannot read pixels (truncated or corrupt?): " +
                              first_line(r.in->geterror()));
    refuse_nonfinite(path, img, opts);
    if (r.convert)
        config.convert(img, r.from, config.linear(), !r.unassociated, opts.threads);
    if (r.unassociated && img.alpha_channel >= 0)
        premultiply(img);
    fill_info(r, info);
    return img;
}

int count_subimages(const std::string& path) {
    QuietStderr quiet;
    check_input_file(path);
    auto in = open_image_input(path, false);
    int n = 1;
    while (in->seek_subimage(n, 0))
        ++n;
    return n;
}

Pyramid read_pyramid(const std::string& path, const ColorConfig& config, const ReadOptions& opts) {
    QuietStderr quiet;
    OpenedInput r = open_input(path, config, opts);
    Pyramid levels;
    for (int m = 0; r.in->seek_subimage(opts.subimage, m); ++m) {
        const ImageSpec spec = r.in->spec();
        Image img(spec.width, spec.height, spec.nchannels);
        img.channelnames = spec.channelnames;
        img.alpha_channel = spec.alpha_channel;
        if (!r.in->read_image(opts.subimage, m, 0, spec.nchannels, TypeFloat, img.pixels.data()))
            throw Error(path, "cannot read MIP level " + std::to_string(m) +
                                  " (truncated or corrupt?): " + first_line(r.in->geterror()));
        refuse_nonfinite(path, img, opts, m);
        if (r.convert)
            config.convert(img, r.from, config.linear(), !r.unassociated, opts.threads);
        if (r.unassociated && img.alpha_channel >= 0)
            premultiply(img);
        levels.push_back(std::move(img));
    }
    if (levels.empty())
        throw Error(path, "has no image");
    return levels;
}

}  // namespace texkit
