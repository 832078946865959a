// The parts' header of an OpenEXR file that ExrChunkWriter writes: the
// bytes OpenImageIO writes (native_exr_header(), else the plugin's), read
// back by OpenEXR's C core from memory, and each part's layout in the file.
#include "exrlayout.h"

#include "texkit/io/exrheader.h"
#include "texkit/io/exrwrite.h"
#include "texkit/io/oiioplugin.h"

#include <algorithm>
#include <cstring>

namespace texkit {

namespace exrwrite {

namespace {

// The last error the C core reported on this thread (keep_exr_error).
thread_local std::string t_exr_error;

}  // namespace

void keep_exr_error(exr_const_context_t, exr_result_t code, const char* msg) {
    t_exr_error = msg ? msg : exr_get_default_error_message(code);
}

std::string exr_message(exr_result_t rv) {
    std::string m = t_exr_error.empty() ? exr_get_default_error_message(rv) : t_exr_error;
    t_exr_error.clear();
    return m.substr(0, m.find('\n'));
}

namespace {

int64_t read_memory(exr_const_context_t, void* user, void* buffer, uint64_t size, uint64_t offset,
                    exr_stream_error_func_ptr_t) {
    const auto& b = *static_cast<MemoryStream*>(user)->bytes;
    if (offset >= b.size())
        return 0;
    const uint64_t n = std::min<uint64_t>(size, b.size() - offset);
    std::memcpy(buffer, b.data() + offset, n);
    return int64_t(n);
}
int64_t memory_size(exr_const_context_t, void* user) {
    return int64_t(static_cast<MemoryStream*>(user)->bytes->size());
}

Context read_header(const std::vector<unsigned char>& bytes, MemoryStream& stream) {
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = &stream;
    init.read_fn = read_memory;
    init.size_fn = memory_size;
    init.error_handler_fn = keep_exr_error;
    init.flags = EXR_CONTEXT_FLAG_SILENT_HEADER_PARSE;
    exr_context_t c = nullptr;
    stream.bytes = &bytes;
    if (exr_start_read(&c, "header", &init) != EXR_ERR_SUCCESS)
        return nullptr;
    return Context(c);
}

// The layout of part p, or false when the fast path does not cover it.
bool describe_part(exr_const_context_t c, int p, const ImageSpec& spec, PartLayout& L) {
    exr_attr_box2i_t dw;
    const exr_attr_chlist_t* ch = nullptr;
    if (exr_get_storage(c, p, &L.storage) || exr_get_compression(c, p, &L.compression) ||
        exr_get_data_window(c, p, &dw) || exr_get_channels(c, p, &ch))
        return false;
    const bool codec = L.compression == EXR_COMPRESSION_NONE ||
                       L.compression == EXR_COMPRESSION_ZIP || L.compression == EXR_COMPRESSION_ZIPS;
    if (!codec || dw.min.x != 0 || dw.min.y != 0 ||
        (L.storage != EXR_STORAGE_SCANLINE && L.storage != EXR_STORAGE_TILED))
        return false;
    L.nchannels = spec.nchannels;
    for (int i = 0; i < ch->num_channels; ++i) {
        const exr_attr_chlist_entry_t& e = ch->entries[i];
        auto it = std::find(spec.channelnames.begin(), spec.channelnames.end(), e.name.str);
        if (e.x_sampling != 1 || e.y_sampling != 1 || e.pixel_type == EXR_PIXEL_UINT ||
            it == spec.channelnames.end())
            return false;
        L.source.push_back(int(it - spec.channelnames.begin()));
        L.bytes.push_back(e.pixel_type == EXR_PIXEL_HALF ? 2 : 4);
        L.pixel_bytes += size_t(L.bytes.back());
    }
    if (L.storage == EXR_STORAGE_SCANLINE) {
        int32_t lines = 1;
        exr_get_scanlines_per_chunk(c, p, &lines);
        L.chunk_rows = lines;
        L.levels.emplace_back(dw.max.x + 1, dw.max.y + 1);
        return true;
    }
    uint32_t tw = 0, th = 0;
    exr_tile_level_mode_t mode;
    exr_tile_round_mode_t round;
    int32_t nx = 0, ny = 0;
    if (exr_get_tile_descriptor(c, p, &tw, &th, &mode, &round) ||
        (mode != EXR_TILE_ONE_LEVEL && mode != EXR_TILE_MIPMAP_LEVELS) ||
        exr_get_tile_levels(c, p, &nx, &ny))
        return false;
    L.tile_w = int(tw);
    L.chunk_rows = int(th);
    for (int l = 0; l < nx; ++l) {
        int32_t w = 0, h = 0;
        exr_get_level_sizes(c, p, l, l, &w, &h);
        L.levels.emplace_back(w, h);
    }
    return true;
}

// The parts' header as OpenImageIO writes it (exrheader.h), or the
// plugin's for the specs native_exr_header() leaves (several parts then
// go to scratch_path; none when it is empty).
std::vector<unsigned char> exr_header(const std::vector<ImageSpec>& specs,
                                      const std::string& scratch_path) {
    std::vector<unsigned char> header = native_exr_header(specs);
    if (header.empty() && (specs.size() == 1 || !scratch_path.empty()))
        header = oiio_exr_header(specs, scratch_path);
    return header;
}

}  // namespace

bool describe_parts(const std::vector<ImageSpec>& specs, const std::string& scratch_path,
                    std::vector<unsigned char>& header, MemoryStream& stream, Context& src,
                    std::vector<PartLayout>& parts) {
    header = exr_header(specs, scratch_path);
    src = header.empty() ? nullptr : read_header(header, stream);
    int count = 0;
    if (!src || exr_get_count(src.get(), &count) || count != int(specs.size()))
        return false;
    for (int p = 0; p < count; ++p) {
        parts.emplace_back();
        if (!describe_part(src.get(), p, specs[size_t(p)], parts.back()))
            return false;
    }
    return true;
}

}  // namespace exrwrite

std::vector<unsigned char> oiio_exr_header(const std::vector<ImageSpec>& parts,
                                           const std::string& scratch_path) {
    const OiioPlugin* plugin = oiio_plugin();
    return plugin ? plugin->exr_header(parts, scratch_path) : std::vector<unsigned char>();
}

}  // namespace texkit
