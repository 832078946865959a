// CascadeWriter (imageio.h): a tiled pyramid (TIFF or OpenEXR) written as
// a MipCascade makes it, level 0's tiles as they come and the smaller
// levels' tiles compressed as soon as their tile row is complete and held
// until level 0 is written.
#include "texkit/io/imageio.h"

#include "bandconverter.h"
#include "texturelevel.h"

#include "texkit/core/error.h"
#include "texkit/io/exrwrite.h"
#include "texkit/io/tiffwrite.h"
#include "texkit/sys/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <map>

namespace texkit {

using imageio::BandConverter;
using imageio::oiio_tiff_forced;
using imageio::texture_level_spec;

namespace {

// The shape of a level, for its spec: no rows.
class LevelShape final : public RowSource {
public:
    LevelShape(const RowSource& like, LevelSize size) : like_(like), size_(size) {}
    int width() const override { return size_.width; }
    int height() const override { return size_.height; }
    int nchannels() const override { return like_.nchannels(); }
    int alpha_channel() const override { return like_.alpha_channel(); }
    const std::vector<std::string>& channelnames() const override { return like_.channelnames(); }
    const float* row(int, std::vector<float>&) const override {
        throw Error("", "internal error: a level's shape has no rows");
    }

private:
    const RowSource& like_;
    LevelSize size_;
};

// The compressed tiles of the levels after the first, kept until their
// directory is written: in an unnamed file in the output's folder
// (O_TMPFILE: it goes with the process, however it ends), else in memory.
class HeldTiles {
public:
    HeldTiles(const std::string& folder, std::string final_path) : final_(std::move(final_path)) {
        fd_ = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    }
    ~HeldTiles() {
        if (fd_ >= 0)
            ::close(fd_);
    }
    HeldTiles(const HeldTiles&) = delete;
    HeldTiles& operator=(const HeldTiles&) = delete;

    size_t add(std::vector<unsigned char>&& tile) {
        if (fd_ < 0) {
            memory_.push_back(std::move(tile));
            return memory_.size() - 1;
        }
        if (::pwrite(fd_, tile.data(), tile.size(), off_t(end_)) != ssize_t(tile.size()))
            throw Error(final_, std::string("cannot hold the tiles of the smaller levels: ") +
                                    std::strerror(errno ? errno : ENOSPC));
        where_.push_back({end_, tile.size()});
        end_ += tile.size();
        return where_.size() - 1;
    }
    std::vector<unsigned char> take(size_t handle) {
        if (fd_ < 0)
            return std::move(memory_[handle]);
        std::vector<unsigned char> tile(where_[handle].second);
        if (::pread(fd_, tile.data(), tile.size(), off_t(where_[handle].first)) != ssize_t(tile.size()))
            throw Error(final_, std::string("cannot read back a held tile: ") + std::strerror(errno));
        return tile;
    }

private:
    std::string final_;
    int fd_ = -1;
    uint64_t end_ = 0;
    std::vector<std::pair<uint64_t, size_t>> where_;
    std::vector<std::vector<unsigned char>> memory_;
};

// The rows of the levels after the first, gathered into whole tile rows:
// flush(level, tile row, its rows) is called once a tile row is complete.
class TileRowGather {
public:
    TileRowGather(const std::vector<LevelSize>& sizes, int tile_h, const RowSource& shape)
        : sizes_(sizes), tile_h_(tile_h), shape_(shape), pending_(sizes.size()) {}

    int tile_rows(int level, int tr) const {
        return std::min(tile_h_, sizes_[size_t(level)].height - tr * tile_h_);
    }
    template <class Flush>
    void put(const LevelRows& rows, Flush&& flush) {
        const int level = rows.level;
        TEXKIT_CHECK(level >= 1 && size_t(level) < sizes_.size());
        const size_t row_values = size_t(rows.width) * size_t(rows.nchannels);
        for (size_t i = 0; i < rows.ys.size(); ++i) {
            const int y = rows.ys[i], tr = y / tile_h_;
            auto it = pending_[size_t(level)].find(tr);
            if (it == pending_[size_t(level)].end()) {
                TileRow fresh;
                fresh.rows = Image::uninitialized(rows.width, tile_rows(level, tr), rows.nchannels);
                fresh.rows.alpha_channel = shape_.alpha_channel();
                fresh.rows.channelnames = shape_.channelnames();
                it = pending_[size_t(level)].emplace(tr, std::move(fresh)).first;
            }
            TileRow& t = it->second;
            std::copy(rows.rows[i].begin(), rows.rows[i].begin() + ptrdiff_t(row_values),
                      t.rows.row(y - tr * tile_h_));
            if (++t.have == t.rows.height) {
                flush(level, tr, t.rows);
                pending_[size_t(level)].erase(it);
            }
        }
    }

private:
    struct TileRow {
        Image rows;  // the tile row's rows so far
        int have = 0;
    };
    std::vector<LevelSize> sizes_;
    int tile_h_;
    const RowSource& shape_;
    std::vector<std::map<int, TileRow>> pending_;  // level -> tile row being filled
};

// What both cascade writers keep: the levels' shapes, the converter, the
// gathered rows and the held tiles of the smaller levels (tile row ->
// handles, per level).
struct CascadeCommon {
    std::string final_path;
    TextureWriteOptions opts;
    std::vector<LevelSize> sizes;
    std::vector<std::unique_ptr<LevelShape>> shapes;
    BandConverter conv;
    TileRowGather gather;
    HeldTiles held;
    std::vector<std::map<int, std::vector<size_t>>> tiles;

    CascadeCommon(const std::string& path, const std::string& fp, const ColorConfig& config,
                  const TextureWriteOptions& o, const std::vector<LevelSize>& s, const RowSource& shape)
        : final_path(fp), opts(o), sizes(s),
          conv(config, o.colorspace, o.data, o.type, false, o.threads),
          gather(s, o.tile_h, shape), held(folder_of(path), fp), tiles(s.size()) {
        for (const LevelSize& size : s)
            shapes.push_back(std::make_unique<LevelShape>(shape, size));
    }
    void hold(int level, int tr, std::vector<std::vector<unsigned char>>&& t) {
        std::vector<size_t>& handles = tiles[size_t(level)][tr];
        for (auto& tile : t)
            handles.push_back(held.add(std::move(tile)));
    }
    std::vector<std::vector<unsigned char>> take(int level, int tr) {
        std::vector<std::vector<unsigned char>> t;
        for (size_t h : tiles[size_t(level)][tr])
            t.push_back(held.take(h));
        return t;
    }
    int tile_row_count(size_t level) const {
        const int nty = (sizes[level].height + opts.tile_h - 1) / opts.tile_h;
        TEXKIT_CHECK_EQ(int(tiles[level].size()), nty);
        return nty;
    }
};

// TIFF: a directory a level, so level 0's directory is written (with the
// late attributes in its tags) before the held tiles follow.
class TiffCascade final : public CascadeWriter {
public:
    TiffCascade(const std::string& path, const std::string& fp, const ColorConfig& config,
                const TextureWriteOptions& o, const std::vector<LevelSize>& sizes,
                const RowSource& shape)
        : c_(path, fp, config, o, sizes, shape), tiff_(path, fp, o.threads) {
        for (size_t k = 0; k < sizes.size(); ++k)
            specs_.push_back(texture_level_spec(*c_.shapes[k], o, "tiff", k == 0));
        tiff_.begin_level(specs_[0]);
    }
    void put_level0(int y0, int y1, const RowSource& src) override {
        tiff_.write_band(y0, y1, c_.conv.band(src, y0, y1));
    }
    void put_rows(const LevelRows& rows) override {
        c_.gather.put(rows, [&](int level, int tr, const Image& band) {
            const int y0 = tr * c_.opts.tile_h;
            const void* px = c_.conv.convert_band(ImageRows(band), 0, band.height);
            c_.hold(level, tr, tiff_.compress_band(specs_[size_t(level)], y0, y0 + band.height, px));
        });
    }
    void close(const ParamValueList& late) override {
        TextureWriteOptions opts = c_.opts;
        for (const auto& p : late)
            opts.attributes.attribute(p.name(), p.type(), p.data());
        tiff_.update_tags(texture_level_spec(*c_.shapes[0], opts, "tiff", true));
        tiff_.end_level();
        const int th = opts.tile_h;
        for (size_t k = 1; k < c_.sizes.size(); ++k) {
            tiff_.begin_level(texture_level_spec(*c_.shapes[k], opts, "tiff", false));
            const int nty = c_.tile_row_count(k);
            for (int tr = 0; tr < nty; ++tr)
                tiff_.write_tiles(tr * th, tr * th + c_.gather.tile_rows(int(k), tr), c_.take(int(k), tr));
            tiff_.end_level();
        }
        tiff_.close();
    }

private:
    CascadeCommon c_;
    TiledTiffWriter tiff_;
    std::vector<ImageSpec> specs_;  // each level's layout (the late attributes come at close)
};

// OpenEXR: one header before every level, so the late attributes are
// written first with stand-in values of the same length (opts' own) and
// patched in place once the file is finished.
class ExrCascade final : public CascadeWriter {
public:
    ExrCascade(const std::string& path, const std::string& fp, const ColorConfig& config,
               const TextureWriteOptions& o, const std::vector<LevelSize>& sizes,
               const RowSource& shape)
        : c_(path, fp, config, o, sizes, shape),
          exr_(ExrChunkWriter::create(path, fp, {texture_level_spec(*c_.shapes[0], o, "openexr", true)},
                                      o.threads)) {
        TEXKIT_CHECK(exr_ != nullptr);
    }
    void put_level0(int y0, int y1, const RowSource& src) override {
        exr_->add_rows(0, 0, y0, y1, static_cast<const float*>(c_.conv.band(src, y0, y1)));
    }
    void put_rows(const LevelRows& rows) override {
        c_.gather.put(rows, [&](int level, int tr, const Image& band) {
            const int y0 = tr * c_.opts.tile_h;
            const float* px = static_cast<const float*>(c_.conv.convert_band(ImageRows(band), 0, band.height));
            c_.hold(level, tr, exr_->compress_tiles(0, level, y0, y0 + band.height, px));
        });
    }
    void close(const ParamValueList& late) override {
        const int th = c_.opts.tile_h;
        for (size_t k = 1; k < c_.sizes.size(); ++k) {
            const int nty = c_.tile_row_count(k);
            for (int tr = 0; tr < nty; ++tr)
                exr_->add_compressed(0, int(k), tr * th, tr * th + c_.gather.tile_rows(int(k), tr),
                                     c_.take(int(k), tr));
        }
        exr_->finish();
        for (const auto& p : late) {
            const std::string now = c_.opts.attributes.get_string(p.name());
            const std::string then = p.get_string();
            if (now == then)
                continue;
            if (now.size() != then.size() || p.type() != TypeDesc::STRING)
                throw Error(c_.final_path, "internal error: late attribute " + p.name() +
                                               " has no stand-in of its length");
            exr_->patch_header(now, then);
        }
    }

private:
    CascadeCommon c_;
    std::unique_ptr<ExrChunkWriter> exr_;
};

}  // namespace

bool CascadeWriter::supports(const TextureWriteOptions& opts, const std::string& final_path,
                             const RowSource& shape) {
    const std::string format = opts.format.empty() ? texture_format_for(final_path) : opts.format;
    if (format == "tiff")
        return !oiio_tiff_forced() && tiled_tiff_supports(texture_level_spec(shape, opts, format, true));
    if (format == "openexr")
        return !is_integer_type(opts.type) &&
               ExrChunkWriter::covers({texture_level_spec(shape, opts, format, true)});
    return false;
}

std::unique_ptr<CascadeWriter> CascadeWriter::create(const std::string& path,
                                                     const std::string& final_path,
                                                     const ColorConfig& config,
                                                     const TextureWriteOptions& opts,
                                                     const std::vector<LevelSize>& sizes,
                                                     const RowSource& shape) {
    TEXKIT_CHECK(supports(opts, final_path, shape));
    const std::string format = opts.format.empty() ? texture_format_for(final_path) : opts.format;
    if (format == "tiff")
        return std::make_unique<TiffCascade>(path, final_path, config, opts, sizes, shape);
    return std::make_unique<ExrCascade>(path, final_path, config, opts, sizes, shape);
}

}  // namespace texkit
