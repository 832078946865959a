// The few string helpers every layer uses, on the standard library.
#pragma once

#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <string_view>
#include <strings.h>

namespace texkit {

inline bool starts_with(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

inline bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && ::strncasecmp(a.data(), b.data(), a.size()) == 0;
}

inline bool istarts_with(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && ::strncasecmp(s.data(), prefix.data(), prefix.size()) == 0;
}

// A codec's message cut to its first line ("unknown error" when empty).
inline std::string first_line(std::string s) {
    const size_t nl = s.find('\n');
    if (nl != std::string::npos)
        s.resize(nl);
    return s.empty() ? std::string("unknown error") : s;
}

// The shortest decimal that reads back as the same number (std::to_chars):
// 0.02f is "0.02", not %.9g's "0.0199999996". Options texts (texkit:options)
// print their numbers so, and a float and the double of its value differ.
inline std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}
inline std::string shortest(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// printf into a std::string.
[[gnu::format(printf, 1, 2)]] inline std::string format_string(const char* fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    char buf[256];
    const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0)
        return {};
    if (size_t(n) < sizeof buf)
        return std::string(buf, size_t(n));
    std::string out(size_t(n) + 1, '\0');
    va_start(ap, fmt);
    std::vsnprintf(out.data(), out.size(), fmt, ap);
    va_end(ap);
    out.resize(size_t(n));
    return out;
}

}  // namespace texkit
