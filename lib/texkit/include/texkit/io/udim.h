// UDIM texture sets: one file per tile of texture space (issue 25).
//
// A name holds a tile token, as the renderers of OpenImageIO's world spell
// them (TextureSystem's udim patterns):
//   <UDIM>, %(UDIM)d   1001 + u + 10 v        wood.1012.exr is u = 1, v = 1
//   <UVTILE>           u<U>_v<V>, from 1      Mudbox and ZBrush: wood_u2_v2.exr
//   <U>, <V>           u + 1, v + 1           wood_u<U>_v<V>.exr
//   <u>, <v>           u, v (from 0)
// u, v are the tile's column and row: texture coordinates (s, t) fall in
// tile (floor(s), floor(t)). A UDIM number spans ten columns, u in 0..9.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace texkit {

struct UdimTile {
    int u = 0, v = 0;
    std::string path;
    int number() const { return 1001 + u + 10 * v; }
};

// Whether name holds a tile token.
bool is_udim_pattern(std::string_view name);

// Throws UsageError(subject, ...) unless pattern's tokens are all in its
// file name and name both u and v (<UDIM>, <UVTILE>, or <U>/<u> with <V>/<v>).
void check_udim_pattern(const std::string& pattern, const std::string& subject);

// The file of tile (u, v) under pattern. Throws UsageError when the pattern
// cannot name it (<UDIM> beyond ten columns).
std::string udim_tile_path(std::string_view pattern, int u, int v);

// Every tile the pattern names that exists, ordered by row then column
// (v, then u). The token must be in the file name, not in a folder.
// Throws Error(pattern, ...) when no tile exists.
std::vector<UdimTile> find_udim_tiles(const std::string& pattern);

// "1001" for <UDIM> and %(UDIM)d patterns, "u1_v1" for the others: how a
// message names a tile.
std::string udim_tile_name(std::string_view pattern, int u, int v);

}  // namespace texkit
