// The scene's JSON, read strictly (scene.h), for the files that read a scene
// (scene.cpp, scene_json.cpp, scene_lights.cpp, scene_objects.cpp): a Node
// is one JSON object whose every key must be asked for, and parse_strict
// refuses duplicate keys and nesting past the limit. Private to them.
#pragma once

#include "texkit/core/error.h"
#include "texkit/core/suggest.h"
#include "texkit/core/words.h"
#include "texkit/scene/scene.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace texkit::scene_detail {

using nlohmann::json;

inline std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

// A word table's entries, as Node::word reads them.
template <class E>
E entry_value(const std::pair<E, const char*>& p) { return p.first; }
template <class E>
const char* entry_word(const std::pair<E, const char*>& p) { return p.second; }
template <class E>
E entry_value(const Word<E>& w) { return w.value; }
template <class E>
const char* entry_word(const Word<E>& w) { return w.word; }

// One JSON object, read strictly: every key must be asked for; check_done()
// reports the first one that was not (an unknown key, probably a typo).
class Node {
public:
    Node(const json& j, std::string path, const std::string& file) : j_(j), path_(std::move(path)), file_(file) {
        if (!j_.is_object())
            fail("must be an object, not " + std::string(j_.type_name()));
    }
    [[noreturn]] void fail(const std::string& what, const std::string& key = "") const {
        throw Error(file_, (key.empty() ? path_ : join(path_, key)) + ": " + what);
    }
    bool has(const std::string& key) {
        used_.insert(key);
        return j_.contains(key);
    }
    const json& at(const std::string& key) {
        if (!has(key))
            missing(key, "missing (required)");
        return j_.at(key);
    }
    // A key that must be there is not: a key not asked for that is near it
    // is the typo ("shadowlight"), else key is missing.
    [[noreturn]] void missing(const std::string& key, const std::string& what) const {
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!used_.count(it.key()))
                if (const std::string hint = did_you_mean(it.key(), {key}); !hint.empty())
                    fail("unknown key" + hint, it.key());
        fail(what, key);
    }
    std::string path(const std::string& key) const { return join(path_, key); }

    double number(const std::string& key, double def, double lo = -HUGE_VAL, double hi = HUGE_VAL) {
        if (!has(key))
            return def;
        const json& v = j_.at(key);
        if (!v.is_number())
            fail("must be a number, not " + std::string(v.type_name()), key);
        const double d = v.get<double>();
        if (!(d >= lo && d <= hi))
            fail("must be between " + num(lo) + " and " + num(hi) + ", not " + num(d), key);
        return d;
    }
    int integer(const std::string& key, int def, int lo, int hi) {
        if (!has(key))
            return def;
        const double d = integral(j_.at(key), key);
        if (d < lo || d > hi)
            fail("must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " + shortest(d),
                 key);
        return int(d);
    }
    // JSON has one number type: 800 and 800.0 are the same integer, 800.5
    // is none. (As a double: exact for every integer a scene can use.)
    double integral(const json& v, const std::string& key) const {
        if (!v.is_number())
            fail("must be an integer, not " + std::string(v.type_name()), key);
        const double d = v.get<double>();
        if (!v.is_number_integer() && d != std::trunc(d))
            fail("must be an integer, not " + shortest(d), key);
        return d;
    }
    bool boolean(const std::string& key, bool def) {
        if (!has(key))
            return def;
        const json& v = j_.at(key);
        if (!v.is_boolean())
            fail("must be true or false, not " + std::string(v.type_name()), key);
        return v.get<bool>();
    }
    std::string string(const std::string& key, const std::string& def) {
        if (!has(key))
            return def;
        const json& v = j_.at(key);
        if (!v.is_string())
            fail("must be a string, not " + std::string(v.type_name()), key);
        return v.get<std::string>();
    }
    // words: pairs (value, word), or a Word table (words.h).
    template <class E, class Entry, size_t N>
    E word(const std::string& key, E def, const Entry (&words)[N]) {
        if (!has(key))
            return def;
        const std::string w = string(key, "");
        std::string list;
        std::vector<std::string> names;
        for (const Entry& p : words) {
            if (w == entry_word(p))
                return entry_value(p);
            list += (list.empty() ? "" : ", ") + std::string(entry_word(p));
            names.push_back(entry_word(p));
        }
        fail("'" + w + "' is not one of " + list + did_you_mean(w, names), key);
    }
    std::vector<double> numbers(const json& v, const std::string& key, size_t n) const {
        if (!v.is_array() || v.size() != n)
            fail("must be an array of " + std::to_string(n) + " numbers", key);
        std::vector<double> out;
        for (const auto& e : v) {
            if (!e.is_number())
                fail("must be an array of " + std::to_string(n) + " numbers", key);
            out.push_back(e.get<double>());
        }
        return out;
    }
    Imath::V3d vec3(const std::string& key, const Imath::V3d& def) {
        if (!has(key))
            return def;
        const auto v = numbers(j_.at(key), key, 3);
        return {v[0], v[1], v[2]};
    }
    Imath::V3f color(const std::string& key, const Imath::V3f& def) {
        if (!has(key))
            return def;
        const json& v = j_.at(key);
        if (v.is_number()) {
            const float g = v.get<float>();
            return {g, g, g};
        }
        const auto c = numbers(v, key, 3);
        return {float(c[0]), float(c[1]), float(c[2])};
    }
    // The keys asked for are the keys this object takes: the nearest is
    // suggested, else they are listed.
    void check_done() const {
        const std::vector<std::string> keys(used_.begin(), used_.end());
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!used_.count(it.key())) {
                const std::string hint = did_you_mean(it.key(), keys);
                std::string list;
                for (const std::string& k : keys)
                    list += (list.empty() ? "" : ", ") + k;
                fail("unknown key" + (hint.empty() ? " (a typo? the keys here: " + list + ")" : hint), it.key());
            }
    }

private:
    static std::string num(double d) {
        std::ostringstream s;
        s << d;
        return s.str();
    }
    // The shortest text that reads back as d (800.0000001, not 800).
    static std::string shortest(double d) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, d);
        return std::string(buf, r.ptr);
    }
    const json& j_;
    std::string path_;
    const std::string& file_;
    std::set<std::string> used_;
};

// Rejects duplicate keys while parsing (nlohmann keeps the last silently),
// naming their JSON path (scene_json.cpp).
json parse_strict(const std::string& text, const std::string& file, int64_t max_depth);

// The parts of a scene (scene_lights.cpp): the camera, the image, the
// lights (each may name a shadow map; require_assets: it must exist).
SceneCamera read_camera(Node c);
SceneImage read_image(Node i);
std::vector<SceneLight> read_lights(Node& n, const std::string& dir, const std::string& file,
                                    bool require_assets);

// The objects (scene_objects.cpp) into sc, each "obj" object as the
// Triangles objects of its file (obj.h), after the lights they may name.
void read_objects(Node& n, const std::string& dir, const std::string& file, const SceneReadOptions& opts,
                  Scene& sc);

}  // namespace texkit::scene_detail
