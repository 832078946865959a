// The strict JSON parse of a scene (scene_json.h): duplicate keys and
// nesting past the limit refused as they are read.
#include "scene_json.h"

namespace texkit::scene_detail {

json parse_strict(const std::string& text, const std::string& file, int64_t max_depth) {
    struct Level {
        bool object;
        std::string key;
        int index = -1;
        std::set<std::string> keys;
    };
    std::vector<Level> stack;
    auto path = [&]() {
        std::string p;
        for (const Level& l : stack) {
            if (l.object && !l.key.empty())
                p = join(p, l.key);
            else if (!l.object && l.index >= 0)
                p += "[" + std::to_string(l.index) + "]";
        }
        return p;
    };
    // Checked as it parses: nlohmann-json has no depth limit of its own,
    // and its copies and dumps recurse.
    auto element = [&]() {
        if (!stack.empty() && !stack.back().object)
            ++stack.back().index;
    };
    auto open = [&](bool object) {
        element();
        if (int64_t(stack.size()) >= max_depth)
            throw Error(file, path().substr(0, 40) + "...: nested more than " + std::to_string(max_depth) +
                                  " levels deep (raise it with --limit json-depth=N)");
        stack.push_back({object, "", -1, {}});
    };
    json::parser_callback_t cb = [&](int, json::parse_event_t ev, json& parsed) {
        switch (ev) {
        case json::parse_event_t::object_start:
            open(true);
            break;
        case json::parse_event_t::array_start:
            open(false);
            break;
        case json::parse_event_t::object_end:
        case json::parse_event_t::array_end:
            stack.pop_back();
            break;
        case json::parse_event_t::key: {
            const std::string k = parsed.get<std::string>();
            Level& l = stack.back();
            l.key = k;
            if (!l.keys.insert(k).second)
                throw Error(file, path() + ": duplicate key");
            break;
        }
        case json::parse_event_t::value:
            element();
            break;
        }
        return true;
    };
    try {
        return json::parse(text, cb);
    } catch (const json::exception& e) {
        // parse errors, and numbers out of range (1e999)
        std::string what = e.what();
        const auto bracket = what.find("] ");
        throw Error(file, "not JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
    }
}

}  // namespace texkit::scene_detail
