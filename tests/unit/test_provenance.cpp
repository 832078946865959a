#include "helpers.h"
#include "texkit/io/imageio.h"
#include "texkit/io/provenance.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Provenance, UpToDateNeedsTheSameProvenanceNotTimes) {
    std::string dir = texkit_test::scratch("provenance_update");
    ColorConfig cfg;
    std::string in = dir + "/in.exr", out = dir + "/out.exr";
    Image img(4, 4, 1);
    TextureWriteOptions o;
    o.type = texkit::TypeDesc::HALF;
    write_texture(in, in, {img}, cfg, o);
    Provenance p{"mipgen", "1", "filter=box", "abc"};
    EXPECT_FALSE(up_to_date(out, {in}, p));  // no output yet
    p.add_to(o.attributes);
    write_texture(out, out, {img}, cfg, o);
    EXPECT_TRUE(up_to_date(out, {in}, p));
    Provenance q = p;
    q.options = "filter=kaiser";
    EXPECT_FALSE(up_to_date(out, {in}, q));
    q = p;
    q.source_hash = "abd";
    EXPECT_FALSE(up_to_date(out, {in}, q));
    // Times do not count, either way (a cluster's nodes have clocks of their
    // own): an input dated after the output, or the output dated long ago.
    std::filesystem::last_write_time(
        in, std::filesystem::last_write_time(out) + std::chrono::hours(24));
    EXPECT_TRUE(up_to_date(out, {in}, p));
    std::filesystem::last_write_time(
        out, std::filesystem::last_write_time(in) - std::chrono::hours(24 * 365 * 20));
    EXPECT_TRUE(up_to_date(out, {in}, p));
    EXPECT_FALSE(up_to_date(out, {in}, q));
    // A missing input is never up to date.
    EXPECT_FALSE(up_to_date(out, {in + ".gone"}, p));
}
