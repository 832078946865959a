// RowSource and ImageRows (core/rows.h): an image seen as rows without a
// copy, the interface's defaults, and rows made on demand that filter to
// the very levels of the image they stand for.
#include "texkit/core/rows.h"
#include "texkit/imaging/mipmap.h"

#include "helpers.h"

#include <gtest/gtest.h>

using namespace texkit;

namespace {

// The rows of an image computed when asked for, into the caller's
// scratch: a source that is not one block of memory.
class ComputedRows final : public RowSource {
public:
    explicit ComputedRows(const Image& img) : img_(img) {}
    int width() const override { return img_.width; }
    int height() const override { return img_.height; }
    int nchannels() const override { return img_.nchannels; }
    int alpha_channel() const override { return img_.alpha_channel; }
    const std::vector<std::string>& channelnames() const override { return img_.channelnames; }
    const float* row(int y, std::vector<float>& scratch) const override {
        const size_t n = size_t(img_.width) * size_t(img_.nchannels);
        scratch.assign(img_.row(y), img_.row(y) + n);
        return scratch.data();
    }

private:
    const Image& img_;
};

}  // namespace

// ImageRows is the image itself: its sizes and names, row y at the image's
// row y (no copy, so a change shows), the whole as one block.
TEST(Rows, ImageRowsIsAViewOfTheImage) {
    Image img = texkit_test::noise_image(5, 3, 4);
    const ImageRows rows(img);
    EXPECT_EQ(rows.width(), 5);
    EXPECT_EQ(rows.height(), 3);
    EXPECT_EQ(rows.nchannels(), 4);
    EXPECT_EQ(rows.alpha_channel(), 3);
    EXPECT_EQ(rows.channelnames(), (std::vector<std::string>{"R", "G", "B", "A"}));
    std::vector<float> scratch;
    for (int y = 0; y < 3; ++y)
        EXPECT_EQ(rows.row(y, scratch), img.pixels.data() + size_t(y) * 5 * 4) << "row " << y;
    EXPECT_TRUE(scratch.empty());  // not used
    EXPECT_EQ(rows.contiguous(), img.pixels.data());
    img.at(2, 1)[0] = 7.5f;
    EXPECT_EQ(rows.row(1, scratch)[2 * 4], 7.5f);
}

// What a source that says nothing more gives: no block, no codes, no rows
// freed, and done_before and prepare do nothing.
TEST(Rows, TheDefaultsPromiseNothing) {
    const Image img = texkit_test::noise_image(4, 4, 1);
    const ComputedRows rows(img);
    EXPECT_EQ(rows.contiguous(), nullptr);
    EXPECT_FALSE(rows.frees_rows());
    unsigned char codes[16] = {};
    EXPECT_FALSE(rows.codes(0, 4, TypeUInt8, "sRGB", false, codes));
    rows.done_before(4, RowSource::kWriter);
    rows.prepare(0, 4);
    std::vector<float> scratch;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            EXPECT_EQ(rows.row(y, scratch)[x], img.at(x, y)[0]);
}

// The filters read rows, not images: rows made on demand give every level
// bit for bit as the image itself does, an exact halving (a box reads two
// rows at once, each into a scratch of its own) and any other ratio.
TEST(Rows, ComputedRowsFilterToTheImagesLevels) {
    for (const LevelSize size : {LevelSize{40, 24}, LevelSize{37, 23}}) {
        const Image img = texkit_test::noise_image(size.width, size.height, 3, 5);
        for (FilterKind f : {FilterKind::Box, FilterKind::Lanczos3}) {
            MipOptions o;
            o.filter = f;
            o.wrap = {Wrap::Periodic, Wrap::Clamp};
            const std::vector<Image> a = build_levels(ImageRows(img), o);
            const std::vector<Image> b = build_levels(ComputedRows(img), o);
            ASSERT_EQ(a.size(), b.size());
            ASSERT_EQ(a.size(), level_sizes(size.width, size.height).size() - 1);
            for (size_t k = 0; k < a.size(); ++k)
                EXPECT_EQ(a[k].pixels, b[k].pixels)
                    << size.width << "x" << size.height << " " << to_string(f) << ", level " << k + 1;
        }
    }
}
