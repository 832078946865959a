// texkit's ImageSpec, TypeDesc and ParamValueList to OpenImageIO's and
// back, field by field: for the plugin (plugin/oiio.cpp) and the tests,
// the only code that has both. Never included by the library itself.
#pragma once

#include "texkit/core/spec.h"

#include <OpenImageIO/imageio.h>

namespace texkit {

inline OIIO::TypeDesc to_oiio(TypeDesc t) {
    return OIIO::TypeDesc(OIIO::TypeDesc::BASETYPE(t.basetype), OIIO::TypeDesc::AGGREGATE(t.aggregate),
                          OIIO::TypeDesc::VECSEMANTICS(t.vecsemantics), t.arraylen);
}

inline TypeDesc from_oiio(OIIO::TypeDesc t) {
    TypeDesc r;
    r.basetype = t.basetype;
    r.aggregate = t.aggregate;
    r.vecsemantics = t.vecsemantics;
    r.arraylen = t.arraylen;
    return r;
}

// Strings travel as arrays of char pointers both ways: an OpenImageIO
// ustring is one such pointer.
static_assert(sizeof(OIIO::ustring) == sizeof(const char*), "ustring is one pointer");

inline OIIO::ImageSpec to_oiio(const ImageSpec& s) {
    OIIO::ImageSpec o(to_oiio(s.format));
    o.x = s.x, o.y = s.y, o.z = s.z;
    o.width = s.width, o.height = s.height, o.depth = s.depth;
    o.full_x = s.full_x, o.full_y = s.full_y, o.full_z = s.full_z;
    o.full_width = s.full_width, o.full_height = s.full_height, o.full_depth = s.full_depth;
    o.tile_width = s.tile_width, o.tile_height = s.tile_height, o.tile_depth = s.tile_depth;
    o.nchannels = s.nchannels;
    for (TypeDesc t : s.channelformats)
        o.channelformats.push_back(to_oiio(t));
    o.channelnames = s.channelnames;
    o.alpha_channel = s.alpha_channel;
    o.z_channel = s.z_channel;
    o.deep = s.deep;
    for (const ParamValue& p : s.extra_attribs)
        o.extra_attribs.add_or_replace(OIIO::ParamValue(p.name(), to_oiio(p.type()), p.nvalues(), p.data()));
    return o;
}

inline ImageSpec from_oiio(const OIIO::ImageSpec& o) {
    ImageSpec s(from_oiio(o.format));
    s.x = o.x, s.y = o.y, s.z = o.z;
    s.width = o.width, s.height = o.height, s.depth = o.depth;
    s.full_x = o.full_x, s.full_y = o.full_y, s.full_z = o.full_z;
    s.full_width = o.full_width, s.full_height = o.full_height, s.full_depth = o.full_depth;
    s.tile_width = o.tile_width, s.tile_height = o.tile_height, s.tile_depth = o.tile_depth;
    s.nchannels = o.nchannels;
    for (OIIO::TypeDesc t : o.channelformats)
        s.channelformats.push_back(from_oiio(t));
    s.channelnames = o.channelnames;
    // A reader may name a channel past the last: OpenImageIO 2.4's GIF
    // reader says alpha is channel 4 of 4. Then the channel named so is it.
    auto channel = [&](int c, std::initializer_list<const char*> names) {
        if (c >= 0 && c < o.nchannels)
            return c;
        for (int k = 0; k < o.nchannels && k < int(o.channelnames.size()); ++k)
            for (const char* n : names)
                if (o.channelnames[size_t(k)] == n)
                    return k;
        return -1;
    };
    s.alpha_channel = o.alpha_channel < 0 ? -1 : channel(o.alpha_channel, {"A", "Alpha", "a"});
    s.z_channel = o.z_channel < 0 ? -1 : channel(o.z_channel, {"Z", "z", "depth"});
    s.deep = o.deep;
    for (const OIIO::ParamValue& p : o.extra_attribs)
        s.extra_attribs.push_back(ParamValue(p.name().string(), from_oiio(p.type()), p.nvalues(), p.data()));
    return s;
}

inline ParamValueList from_oiio(const OIIO::ParamValueList& o) {
    ParamValueList r;
    for (const OIIO::ParamValue& p : o)
        r.push_back(ParamValue(p.name().string(), from_oiio(p.type()), p.nvalues(), p.data()));
    return r;
}

inline OIIO::ParamValueList to_oiio(const ParamValueList& l) {
    OIIO::ParamValueList r;
    for (const ParamValue& p : l)
        r.push_back(OIIO::ParamValue(p.name(), to_oiio(p.type()), p.nvalues(), p.data()));
    return r;
}

}  // namespace texkit
