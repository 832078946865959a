// The differential oracle of texkit's own codecs (issue 20): a file read
// through texkit's codec (codecs.h) and through OpenImageIO must give the
// same spec, the attributes that texkit uses, and the same pixels to the
// bit, in the file's type and as float, for every subimage and MIP level;
// or both must refuse it.
#pragma once

#include "texkit/io/codecs.h"
#include "texkit/core/error.h"
#include "texkit/io/oiioconvert.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace texkit_test {

// The attributes texkit reads from a file (grep the library for
// get_string_attribute and find_attribute), and every texkit:* one.
inline bool texkit_uses(const std::string& name) {
    static const char* const kUsed[] = {"DateTime", "ImageDescription", "compression", "oiio:ColorSpace",
                                        "oiio:Gamma", "oiio:UnassociatedAlpha", "textureformat", "wrapmodes",
                                        "worldtocamera", "worldtoscreen", "Orientation", "envmap"};
    for (const char* n : kUsed)
        if (name == n)
            return true;
    return name.rfind("texkit:", 0) == 0;
}

// Every attribute, in the same order, with the same name, type and values.
inline void expect_same_attributes(const texkit::ParamValueList& ours, const texkit::ParamValueList& theirs,
                                   const std::string& where) {
    auto names = [](const texkit::ParamValueList& l) {
        std::string s;
        for (const texkit::ParamValue& p : l)
            s += p.name() + " ";
        return s;
    };
    ASSERT_EQ(names(ours), names(theirs)) << where;
    for (size_t i = 0; i < ours.size(); ++i) {
        const texkit::ParamValue &a = ours[i], &b = theirs[i];
        EXPECT_EQ(a.type(), b.type()) << where << ": " << a.name() << " " << a.type().c_str() << " vs "
                                      << b.type().c_str();
        EXPECT_EQ(a.nvalues(), b.nvalues()) << where << ": " << a.name();
        if (a.type() != b.type() || a.nvalues() != b.nvalues())
            continue;
        if (a.type().basetype == texkit::TypeDesc::STRING) {
            for (size_t k = 0; k < a.type().basevalues() * size_t(a.nvalues()); ++k)
                EXPECT_EQ(a.get_ustring(int(k)), b.get_ustring(int(k))) << where << ": " << a.name() << "[" << k << "]";
        } else {
            EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.datasize()))
                << where << ": " << a.name() << " = " << a.get_string(1024) << " vs " << b.get_string(1024);
        }
    }
}

// all_attributes: every attribute as OpenImageIO gives it (expect_same_attributes),
// else those texkit reads.
inline void expect_same_spec(const texkit::ImageSpec& ours, const texkit::ImageSpec& theirs, const std::string& where,
                             bool all_attributes = false) {
    EXPECT_EQ(ours.width, theirs.width) << where;
    EXPECT_EQ(ours.height, theirs.height) << where;
    EXPECT_EQ(ours.x, theirs.x) << where;
    EXPECT_EQ(ours.y, theirs.y) << where;
    EXPECT_EQ(ours.full_x, theirs.full_x) << where;
    EXPECT_EQ(ours.full_y, theirs.full_y) << where;
    EXPECT_EQ(ours.full_width, theirs.full_width) << where;
    EXPECT_EQ(ours.full_height, theirs.full_height) << where;
    EXPECT_EQ(ours.full_depth, theirs.full_depth) << where;
    EXPECT_EQ(ours.nchannels, theirs.nchannels) << where;
    EXPECT_EQ(ours.format, theirs.format) << where << ": " << ours.format.c_str() << " vs " << theirs.format.c_str();
    EXPECT_EQ(ours.channelnames, theirs.channelnames) << where;
    EXPECT_EQ(ours.alpha_channel, theirs.alpha_channel) << where;
    EXPECT_EQ(ours.z_channel, theirs.z_channel) << where;
    EXPECT_EQ(ours.channelformats.size(), theirs.channelformats.size()) << where;
    for (size_t c = 0; c < ours.channelformats.size() && c < theirs.channelformats.size(); ++c)
        EXPECT_EQ(ours.channelformats[c], theirs.channelformats[c]) << where << ": channel " << c;
    EXPECT_EQ(ours.tile_width, theirs.tile_width) << where;
    EXPECT_EQ(ours.tile_height, theirs.tile_height) << where;
    if (all_attributes)
        expect_same_attributes(ours.extra_attribs, theirs.extra_attribs, where);
    for (const texkit::ParamValue& p : theirs.extra_attribs) {
        if (!texkit_uses(p.name()))
            continue;
        const texkit::ParamValue* q = ours.find_attribute(p.name());
        ASSERT_TRUE(q != nullptr) << where << ": no " << p.name() << " (OpenImageIO: " << p.get_string() << ")";
        EXPECT_EQ(q->type(), p.type()) << where << ": " << p.name();
        EXPECT_EQ(q->get_string(1024), p.get_string(1024)) << where << ": " << p.name();
    }
    for (const texkit::ParamValue& q : ours.extra_attribs) {
        if (texkit_uses(q.name())) {
            EXPECT_TRUE(theirs.find_attribute(q.name())) << where << ": " << q.name() << " is not OpenImageIO's";
        }
    }
}

// Reads path both ways; returns how many images (subimage, level) it compared.
inline int expect_reads_as_oiio(const std::string& path, const std::string& format_name, bool all_attributes = false) {
    std::unique_ptr<texkit::ImageInput> ours;
    std::string our_error;
    try {
        ours = texkit::open_image_input(path, true);
    } catch (const texkit::Error& e) {
        our_error = e.what();
    }
    OIIO::ImageSpec hint;
    hint.attribute("oiio:UnassociatedAlpha", 1);
    auto theirs = OIIO::ImageInput::open(path, &hint);
    if (!theirs) {
        EXPECT_FALSE(ours) << path << ": OpenImageIO refuses it (" << OIIO::geterror() << "), texkit reads it";
        return 0;
    }
    if (theirs->spec().image_bytes() > (size_t(64) << 20))
        return 0;  // a header that claims more than a test should hold (limits.h refuses such files)
    if (!ours) {
        // OpenImageIO may open what it cannot decode: both must fail on the pixels.
        std::vector<unsigned char> px(theirs->spec().image_bytes());
        EXPECT_FALSE(theirs->read_image(0, 0, 0, theirs->spec().nchannels, theirs->spec().format, px.data()))
            << path << ": texkit refuses it (" << our_error << "), OpenImageIO reads it";
        return 0;
    }
    EXPECT_EQ(std::string(ours->format_name()), format_name) << path << ": not read by texkit's own codec";
    int images = 0, sub = 0;
    for (; theirs->seek_subimage(sub, 0); ++sub) {
        int mip = 0;
        for (; theirs->seek_subimage(sub, mip); ++mip, ++images) {
            const std::string where = path + " subimage " + std::to_string(sub) + " level " + std::to_string(mip);
            EXPECT_TRUE(ours->seek_subimage(sub, mip)) << where;
            const texkit::ImageSpec ts = texkit::from_oiio(theirs->spec());
            expect_same_spec(ours->spec(), ts, where, all_attributes);
            const int nc = ts.nchannels;
            std::vector<unsigned char> a(ts.image_bytes()), b(ts.image_bytes());
            const bool ra = ours->read_image(sub, mip, 0, nc, ts.format, a.data());
            const bool rb = theirs->read_image(sub, mip, 0, nc, theirs->spec().format, b.data());
            EXPECT_EQ(ra, rb) << where << ": texkit " << ours->geterror() << ", OpenImageIO " << theirs->geterror();
            if (!ra || !rb)
                continue;  // both refuse the pixels: what each left in its buffer is no answer
            EXPECT_TRUE(a == b) << where << ": other codes";
            std::vector<float> fa(ts.image_pixels() * size_t(nc)), fb(fa.size());
            ours->read_image(sub, mip, 0, nc, texkit::TypeFloat, fa.data());
            theirs->read_image(sub, mip, 0, nc, OIIO::TypeFloat, fb.data());
            EXPECT_EQ(0, std::memcmp(fa.data(), fb.data(), fa.size() * sizeof(float))) << where << ": other floats";
        }
        EXPECT_FALSE(ours->seek_subimage(sub, mip)) << path << ": more MIP levels in subimage " << sub;
    }
    EXPECT_FALSE(ours->seek_subimage(sub, 0)) << path << ": more subimages";
    EXPECT_FALSE(ours->seek_subimage(0, images > 0 ? 1 << 20 : 1)) << path;
    return images;
}

}  // namespace texkit_test
