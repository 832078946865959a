// texkit-oiio.so: OpenImageIO behind texkit's codec interface (codec.h,
// oiioplugin.h). The one place where texkit's ImageSpec, TypeDesc and
// ParamValueList meet OpenImageIO's: they are converted field by field.
// No exception leaves this file; failures come back as false or null and
// a message.
#include "texkit/io/oiioconvert.h"
#include "texkit/io/oiioplugin.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <exception>

namespace texkit {

namespace {

// Runs f, turning an exception (OpenImageIO's readers throw some) into false.
template <class F>
bool guarded(std::string& error, F&& f) {
    try {
        return f();
    } catch (const std::exception& e) {
        error = e.what();
    } catch (...) {
        error = "unknown exception in OpenImageIO";
    }
    return false;
}

class OiioInput final : public ImageInput {
public:
    explicit OiioInput(std::unique_ptr<OIIO::ImageInput> in) : in_(std::move(in)) { spec_ = from_oiio(in_->spec()); }
    const char* format_name() const override { return in_->format_name(); }
    const ImageSpec& spec() const override { return spec_; }
    bool seek_subimage(int subimage, int miplevel) override {
        return guarded(error_, [&] {
            if (!in_->seek_subimage(subimage, miplevel))
                return false;
            spec_ = from_oiio(in_->spec());
            return true;
        });
    }
    bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend,
                        TypeDesc format, void* data) override {
        return guarded(error_, [&] {
            return in_->read_scanlines(subimage, miplevel, ybegin, yend, 0, chbegin, chend, to_oiio(format), data);
        });
    }
    bool read_image(int subimage, int miplevel, int chbegin, int chend, TypeDesc format, void* data) override {
        return guarded(error_, [&] {
            return in_->read_image(subimage, miplevel, chbegin, chend, to_oiio(format), data);
        });
    }
    std::string geterror() override {
        std::string e = error_.empty() ? in_->geterror() : error_;
        error_.clear();
        return e;
    }

private:
    std::unique_ptr<OIIO::ImageInput> in_;
    ImageSpec spec_;
    std::string error_;
};

class OiioOutput final : public ImageOutput {
public:
    explicit OiioOutput(std::unique_ptr<OIIO::ImageOutput> out) : out_(std::move(out)) {}
    const char* format_name() const override { return out_->format_name(); }
    bool supports(const std::string& feature) const override { return out_->supports(feature) != 0; }
    bool open(const std::string& path, const ImageSpec& spec, OpenMode mode) override {
        return guarded(error_, [&] {
            spec_ = spec;
            return out_->open(path, to_oiio(spec), OIIO::ImageOutput::OpenMode(mode));
        });
    }
    bool open(const std::string& path, int subimages, const ImageSpec* specs) override {
        return guarded(error_, [&] {
            std::vector<OIIO::ImageSpec> o;
            for (int i = 0; i < subimages; ++i)
                o.push_back(to_oiio(specs[i]));
            if (subimages > 0)
                spec_ = specs[0];
            return out_->open(path, subimages, o.data());
        });
    }
    const ImageSpec& spec() const override { return spec_; }
    bool write_image(TypeDesc format, const void* data) override {
        return guarded(error_, [&] { return out_->write_image(to_oiio(format), data); });
    }
    bool write_tile(int x, int y, int z, TypeDesc format, const void* data) override {
        return guarded(error_, [&] { return out_->write_tile(x, y, z, to_oiio(format), data); });
    }
    bool write_tiles(int xbegin, int xend, int ybegin, int yend, int zbegin, int zend, TypeDesc format,
                     const void* data) override {
        return guarded(error_, [&] {
            return out_->write_tiles(xbegin, xend, ybegin, yend, zbegin, zend, to_oiio(format), data);
        });
    }
    bool close() override {
        return guarded(error_, [&] { return out_->close(); });
    }
    std::string geterror() override {
        std::string e = error_.empty() ? out_->geterror() : error_;
        error_.clear();
        return e;
    }

private:
    std::unique_ptr<OIIO::ImageOutput> out_;
    ImageSpec spec_;
    std::string error_;
};

const char* plugin_version() { return OIIO_VERSION_STRING; }

std::unique_ptr<ImageInput> open_input(const std::string& path, const ImageSpec* hints, std::string& error) {
    std::unique_ptr<ImageInput> r;
    guarded(error, [&] {
        OIIO::ImageSpec h;
        if (hints)
            h = to_oiio(*hints);
        auto in = OIIO::ImageInput::open(path, hints ? &h : nullptr);
        if (!in) {
            error = OIIO::geterror();
            return false;
        }
        r = std::make_unique<OiioInput>(std::move(in));
        return true;
    });
    return r;
}

std::unique_ptr<ImageOutput> create_output(const std::string& name, std::string& error) {
    std::unique_ptr<ImageOutput> r;
    guarded(error, [&] {
        auto out = OIIO::ImageOutput::create(name);
        if (!out) {
            error = OIIO::geterror();
            return false;
        }
        r = std::make_unique<OiioOutput>(std::move(out));
        return true;
    });
    return r;
}

// OpenEXR writes the header (and a zeroed chunk table) when the file is
// opened; the pixels never come. One part goes to memory; OpenImageIO 2.4
// writes several parts to their file whatever the proxy says, so they go
// to scratch_path (the caller's own temporary), read back here.
std::vector<unsigned char> exr_header(const std::vector<ImageSpec>& parts, const std::string& scratch_path) {
    std::vector<unsigned char> header;
    std::string error;
    guarded(error, [&] {
        auto out = OIIO::ImageOutput::create("openexr");
        if (!out)
            return false;
        std::vector<unsigned char> bytes;
        OIIO::Filesystem::IOVecOutput proxy(bytes);
        std::vector<OIIO::ImageSpec> specs;
        for (const ImageSpec& p : parts)
            specs.push_back(to_oiio(p));
        if (specs.size() == 1) {
            void* proxy_ptr = &proxy;  // the attribute holds the pointer itself
            specs[0].attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy_ptr);
            if (!out->open(scratch_path, specs[0]))
                return false;
            header = bytes;
            out.reset();  // closes; what it adds to the proxy is not used
            return true;
        }
        if (!out->open(scratch_path, int(specs.size()), specs.data()))
            return false;
        out.reset();
        if (FILE* f = std::fopen(scratch_path.c_str(), "rb")) {
            unsigned char buf[1 << 16];
            for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;)
                header.insert(header.end(), buf, buf + n);
            std::fclose(f);
        }
        return true;
    });
    return header;
}

const OiioPlugin kPlugin = [] {
    OiioPlugin p;
    p.version = plugin_version;
    p.open_input = open_input;
    p.create_output = create_output;
    p.exr_header = exr_header;
    return p;
}();

}  // namespace

}  // namespace texkit

extern "C" __attribute__((visibility("default"))) const texkit::OiioPlugin* texkit_oiio_plugin() {
    return &texkit::kPlugin;
}
