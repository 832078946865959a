// The limits every reader checks before it allocates (issue 12), and their
// overrides: --max-side and --max-gib, and --limit KEY=N for the others
// (parse_limit). Each error names its limit and how to raise it.
#pragma once

#include <cstdint>
#include <string>

namespace texkit {

struct Limits {
    int64_t max_side = 65536;                    // image pixels, per side (--max-side)
    int64_t max_bytes = int64_t(16) << 30;       // float pixels in memory (--max-gib)
    int64_t max_channels = 1024;                 // image channels (--limit channels=N)
    int64_t max_pixels_per_byte = 10000;         // pixels a header claims per byte of its file (--limit pixels-per-byte=N)
    int64_t max_json_depth = 128;                // scene nesting (--limit json-depth=N)
    int64_t max_scene_bytes = int64_t(64) << 20; // a scene file (--limit scene-mib=N)
    int64_t max_face_vertices = 65536;           // an OBJ face (--limit face-vertices=N)
    int64_t max_line_bytes = int64_t(1) << 20;   // an OBJ or MTL line (--limit line-mib=N)
};

// The keys of --limit, as one line for --help and the man pages.
const char* limit_keys();
// Applies "KEY=N" to limits; returns "" or what is wrong (for CLI11).
std::string parse_limit(const std::string& key_value, Limits& limits);

}  // namespace texkit
