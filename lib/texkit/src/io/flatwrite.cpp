// Flat (scanline) files: write_flat, through texkit's PNG, OpenEXR and HDR
// writers or OpenImageIO's, and write_data_subimages (imageio.h).
#include "texkit/io/imageio.h"

#include "bandconverter.h"
#include "quietstderr.h"

#include "texkit/core/error.h"
#include "texkit/core/strutil.h"
#include "texkit/io/codecs.h"
#include "texkit/io/exrwrite.h"
#include "texkit/io/hdr.h"
#include "texkit/io/oiioplugin.h"
#include "texkit/io/pngwrite.h"

#include <algorithm>

namespace texkit {

using imageio::BandConverter;
using imageio::make_spec;
using imageio::pack_description;
using imageio::QuietStderr;
using imageio::write_exr_bands;

void write_flat(const std::string& path, const std::string& final_path, const Image& img,
                const ColorConfig& config, TypeDesc type,
                const std::string& colorspace, bool data,
                const ParamValueList& attributes, int threads) {
    write_flat(path, final_path, ImageRows(img), config, type, colorspace, data, attributes,
               threads);
}

void write_flat(const std::string& path, const std::string& final_path, const RowSource& img,
                const ColorConfig& config, TypeDesc type,
                const std::string& colorspace, bool data,
                const ParamValueList& attributes, int threads) {
    ImageSpec spec = make_spec(img, type);
    // Formats that store unassociated alpha get it directly from us.
    const std::string fmt = format_for_name(final_path);
    const bool unassociated = img.alpha_channel() >= 0 &&
                              (fmt == "png" || fmt == "targa" || fmt == "webp" || fmt == "gif");
    if (unassociated)
        spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!data && !colorspace.empty())
        spec.attribute("oiio:ColorSpace", colorspace);
    for (const auto& p : attributes)
        spec.attribute(p.name(), p.type(), p.data());
    if (fmt == "tiff")
        pack_description(spec, attributes);
    BandConverter conv(config, colorspace, data, type, unassociated, threads);
    // PNG: texkit's parallel encoder (pngwrite.h), band by band as the rows
    // are converted, every write checked. A 2- or 4-channel image without
    // alpha stays with OpenImageIO, which divides it by its last channel.
    if (fmt == "png" && png_spec_supported(spec) && (spec.nchannels % 2 == 1 || unassociated)) {
        PngWriteOptions po;
        po.threads = threads;
        PngWriter png(path, final_path, spec, po);
        for (int y = 0; y < img.height(); y += png.rows_per_call()) {
            const int y1 = std::min(img.height(), y + png.rows_per_call());
            png.write_rows(y1 - y, conv.band(img, y, y1));
        }
        png.finish();
        return;
    }
    if (fmt == "openexr")
        if (auto exr = ExrChunkWriter::create(path, final_path, {spec}, threads)) {
            write_exr_bands(*exr, 0, 0, img, conv);
            exr->finish();
            return;
        }
    // Radiance HDR: texkit's RGBE writer (hdr.h), OpenImageIO's bytes.
    if (fmt == "hdr" && spec.nchannels == 3 && type == TypeFloat) {
        const float* rgb = static_cast<const float*>(conv.band(img, 0, img.height()));
        write_hdr(path, final_path, img.width(), img.height(), rgb);
        return;
    }
    auto out = create_image_output(final_path, final_path);
    const void* buf = conv.band(img, 0, img.height());
    if (!out->open(path, spec) || !out->write_image(conv.buffer_type(), buf) || !out->close())
        throw Error(final_path, "cannot write: " + first_line(out->geterror()));
    // Some writers (PNG) do not report a failed write, a full disk among
    // them; read the file back whole before it may be committed.
    if (fmt != "tiff" && fmt != "openexr") {
        QuietStderr quiet;
        std::string error;
        auto in = oiio_plugin()->open_input(path, nullptr, error);
        std::vector<unsigned char> back(in ? in->spec().image_bytes() : 0);
        if (!in || !in->read_image(0, 0, 0, in->spec().nchannels, in->spec().format, back.data()))
            throw Error(final_path, "the written file does not read back (disk full?): " +
                                        first_line(in ? in->geterror() : error));
    }
}

void write_data_subimages(const std::string& path, const std::string& final_path,
                          const std::vector<const Image*>& images,
                          const std::vector<ParamValueList>& attributes, TypeDesc type) {
    const std::string fmt = format_for_name(final_path);
    if (images.size() > 1 && fmt != "openexr" && fmt != "tiff")
        throw UsageError(final_path, "a " + (fmt.empty() ? std::string("file of this kind") : fmt + " file") +
                                         " holds one image; write .exr or .tif, or name six files with %");
    const bool tiff = fmt == "tiff";
    std::vector<ImageSpec> specs;
    for (size_t i = 0; i < images.size(); ++i) {
        ImageSpec spec = make_spec(ImageRows(*images[i]), type);
        for (const auto& p : attributes[i])
            spec.attribute(p.name(), p.type(), p.data());
        if (tiff)
            pack_description(spec, attributes[i]);
        specs.push_back(spec);
    }
    if (fmt == "openexr")
        if (auto exr = ExrChunkWriter::create(path, final_path, specs, 0)) {
            for (size_t i = 0; i < images.size(); ++i)
                write_exr_bands(*exr, int(i), 0, images[i]->height,
                                size_t(images[i]->width) * size_t(images[i]->nchannels), [&](int y0, int) {
                    return images[i]->row(y0);
                });
            exr->finish();
            return;
        }
    auto out = create_image_output(final_path, final_path);
    bool ok = out->open(path, int(specs.size()), specs.data());
    for (size_t i = 0; ok && i < images.size(); ++i) {
        if (i > 0)
            ok = out->open(path, specs[i], ImageOutput::AppendSubimage);
        ok = ok && out->write_image(TypeFloat, images[i]->pixels.data());
    }
    if (!ok || !out->close())
        throw Error(final_path, "cannot write: " + first_line(out->geterror()));
}

}  // namespace texkit
