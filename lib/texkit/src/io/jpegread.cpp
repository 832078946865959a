#include "texkit/io/jpegread.h"
#include "texkit/core/magic.h"

#include "texkit/io/codecs.h"
#include "texkit/core/error.h"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <jpeglib.h>

namespace texkit {

namespace {

// libjpeg's errors and warnings both end the decode: longjmp back to the
// call that started it, with the message kept.
struct ErrorJump {
    jpeg_error_mgr mgr;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = {0};
};

void error_exit(j_common_ptr c) {
    ErrorJump* e = reinterpret_cast<ErrorJump*>(c->err);
    (*c->err->format_message)(c, e->message);
    std::longjmp(e->jump, 1);
}

void emit_message(j_common_ptr c, int level) {
    if (level < 0)  // a warning: premature end of data, corrupt data, ...
        error_exit(c);
}

// EXIF (a TIFF structure inside APP1): the IFD0 tags texkit reads.
class Exif {
public:
    Exif(const unsigned char* d, size_t n) : d_(d), n_(n) {}
    void read(ImageSpec& spec) const {
        if (n_ < 14 || std::memcmp(d_, "Exif\0\0", 6) != 0)
            return;
        const size_t t = 6;  // the TIFF header
        big_ = d_[t] == 'M';
        if (u16(t + 2) != 42)
            return;
        const size_t ifd = t + u32(t + 4);
        if (ifd + 2 > n_)
            return;
        const int count = u16(ifd);
        for (int i = 0; i < count; ++i) {
            const size_t e = ifd + 2 + size_t(i) * 12;
            if (e + 12 > n_)
                return;
            const int tag = u16(e), type = u16(e + 2);
            const uint32_t num = u32(e + 4);
            if (tag == 274 && type == 3 && num == 1) {
                const uint16_t o = uint16_t(u16(e + 8));  // (a SHORT, as OpenImageIO keeps it)
                spec.attribute("Orientation", TypeUInt16, &o);
            }
            else if ((tag == 270 || tag == 306) && type == 2)
                spec.attribute(tag == 270 ? "ImageDescription" : "DateTime", ascii(t, e + 8, num));
        }
    }

private:
    uint32_t u16(size_t at) const {
        return at + 2 > n_ ? 0 : big_ ? uint32_t(d_[at] << 8 | d_[at + 1]) : uint32_t(d_[at] | d_[at + 1] << 8);
    }
    uint32_t u32(size_t at) const {
        return at + 4 > n_ ? 0 : big_ ? (u16(at) << 16 | u16(at + 2)) : (u16(at) | u16(at + 2) << 16);
    }
    std::string ascii(size_t tiff, size_t field, uint32_t num) const {
        const size_t at = num <= 4 ? field : tiff + u32(field);
        if (at > n_ || num > n_ - at)
            return {};
        std::string s(reinterpret_cast<const char*>(d_ + at), num);
        while (!s.empty() && s.back() == '\0')
            s.pop_back();
        return s;
    }
    const unsigned char* d_;
    size_t n_;
    mutable bool big_ = false;
};

class JpegInput final : public SingleImageInput {
public:
    explicit JpegInput(const std::string& path) : path_(path) {}
    ~JpegInput() override { close(); }
    // Opens the file and reads its header; false with error_ set. declined:
    // a colour model texkit leaves to the plugin.
    bool open(bool& declined);
    const char* format_name() const override { return "jpeg"; }
    const ImageSpec& spec() const override { return spec_; }
    bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend,
                        TypeDesc format, void* data) override;

private:
    bool start(bool& declined);
    void describe();
    bool rows(int n, unsigned char* dst, size_t stride);
    void close() {
        if (!file_)
            return;
        jpeg_destroy_decompress(&cinfo_);
        std::fclose(file_);
        file_ = nullptr;
    }
    std::string path_;
    std::FILE* file_ = nullptr;
    jpeg_decompress_struct cinfo_{};
    ErrorJump err_;
    ImageSpec spec_;
    int next_ = 0;
    bool finished_ = false;
};

bool JpegInput::open(bool& declined) {
    file_ = std::fopen(path_.c_str(), "rb");
    if (!file_)
        return fail(std::strerror(errno));
    cinfo_.err = jpeg_std_error(&err_.mgr);
    err_.mgr.error_exit = error_exit;
    err_.mgr.emit_message = emit_message;
    jpeg_create_decompress(&cinfo_);
    jpeg_stdio_src(&cinfo_, file_);
    jpeg_save_markers(&cinfo_, JPEG_APP0 + 1, 0xffff);
    jpeg_save_markers(&cinfo_, JPEG_COM, 0xffff);
    next_ = 0;
    finished_ = false;
    if (!start(declined))
        return false;
    describe();
    return true;
}

// The spec, from the header and the saved markers (in file order: EXIF's
// description first, a comment only where there is none).
void JpegInput::describe() {
    spec_ = ImageSpec(int(cinfo_.output_width), int(cinfo_.output_height), cinfo_.output_components, TypeUInt8);
    for (jpeg_saved_marker_ptr m = cinfo_.marker_list; m; m = m->next)
        if (m->marker == JPEG_APP0 + 1)
            Exif(m->data, m->data_length).read(spec_);
    for (jpeg_saved_marker_ptr m = cinfo_.marker_list; m; m = m->next)
        if (m->marker == JPEG_COM && !spec_.find_attribute("ImageDescription", TypeString))
            spec_.attribute("ImageDescription", std::string(reinterpret_cast<const char*>(m->data), m->data_length));
    spec_.attribute("oiio:ColorSpace", "sRGB");
}

// (No object with a destructor lives in a frame that longjmp leaves.)
bool JpegInput::start(bool& declined) {
    if (setjmp(err_.jump))
        return fail(err_.message);
    jpeg_read_header(&cinfo_, TRUE);
    if (cinfo_.num_components != 1 && cinfo_.num_components != 3) {
        declined = true;
        return false;
    }
    cinfo_.out_color_space = cinfo_.num_components == 3 ? JCS_RGB : JCS_GRAYSCALE;
    jpeg_start_decompress(&cinfo_);
    return true;
}

bool JpegInput::rows(int n, unsigned char* dst, size_t stride) {
    if (setjmp(err_.jump))
        return fail(err_.message);
    for (int i = 0; i < n; ++i) {
        JSAMPROW row = dst + stride * size_t(i);
        if (jpeg_read_scanlines(&cinfo_, &row, 1) != 1)
            return fail("ends early");
    }
    next_ += n;
    if (next_ == int(cinfo_.output_height) && !finished_) {
        jpeg_finish_decompress(&cinfo_);  // reads to the end marker: a cut there is an error too
        finished_ = true;
    }
    return true;
}

bool JpegInput::read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend,
                               TypeDesc format, void* data) {
    if (subimage != 0 || miplevel != 0 || ybegin < 0 || yend > spec_.height || ybegin > yend)
        return fail("no such scanlines");
    if (ybegin < next_) {
        close();
        bool declined = false;
        if (!open(declined))
            return false;
    }
    const size_t row = spec_.scanline_bytes();
    std::vector<unsigned char> skip(row);
    while (next_ < ybegin)
        if (!rows(1, skip.data(), row))
            return false;
    const bool direct = format == TypeUInt8 && chbegin == 0 && chend == spec_.nchannels;
    std::vector<unsigned char> buf(direct ? 0 : row * size_t(yend - ybegin));
    unsigned char* dst = direct ? static_cast<unsigned char*>(data) : buf.data();
    if (!rows(yend - ybegin, dst, row))
        return false;
    return direct || convert_pixels(TypeUInt8, buf.data(), spec_.nchannels, chbegin, chend, format, data,
                                    size_t(spec_.width) * size_t(yend - ybegin)) ||
           fail(std::string("cannot convert uint8 to ") + format.c_str());
}

bool has_jpeg_magic(const std::string& path) {
    return file_format(path) == "jpg";
}

}  // namespace

std::unique_ptr<ImageInput> open_jpeg_input(const std::string& path) {
    if (!has_jpeg_magic(path))
        return nullptr;
    auto in = std::make_unique<JpegInput>(path);
    bool declined = false;
    if (!in->open(declined)) {
        if (declined)
            return nullptr;
        throw Error(path, "cannot read: " + in->geterror());
    }
    return in;
}

}  // namespace texkit
