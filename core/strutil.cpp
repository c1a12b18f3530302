#include "core/strutil.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace lucent {

namespace {
template <class T> std::string formatShortest(T v) {
    char buf[64];
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}
}  // namespace

std::string formatFloat(float v) { return formatShortest(v); }
std::string formatDouble(double v) { return formatShortest(v); }
std::string formatVec(const glm::vec2& v) { return formatFloat(v.x) + " " + formatFloat(v.y); }
std::string formatVec(const glm::vec3& v) {
    return formatFloat(v.x) + " " + formatFloat(v.y) + " " + formatFloat(v.z);
}
std::string formatSize(const glm::ivec3& d) {
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

std::string formatSize(const glm::ivec2& d) { return std::to_string(d.x) + "x" + std::to_string(d.y); }

std::string formatVec(const glm::vec4& v) {
    return formatFloat(v.x) + " " + formatFloat(v.y) + " " + formatFloat(v.z) + " " +
           formatFloat(v.w);
}

std::string trim(std::string_view s) {
    const char* ws = " \t\r\n";
    auto b = s.find_first_not_of(ws);
    if (b == std::string_view::npos) return {};
    auto e = s.find_last_not_of(ws);
    return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> split(std::string_view s, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        auto pos = s.find(sep, start);
        out.emplace_back(s.substr(start, pos == std::string_view::npos ? pos : pos - start));
        if (pos == std::string_view::npos) break;
        start = pos + 1;
    }
    return out;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i) out += sep;
        out += parts[i];
    }
    return out;
}

void appendUnique(std::vector<std::string>& list, const std::string& s) {
    if (std::find(list.begin(), list.end(), s) == list.end()) list.push_back(s);
}

std::string toLower(std::string_view s) {
    std::string out(s);
    for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

namespace {
template <class T> T parseNumber(std::string_view raw, const std::string& what, const char* kind) {
    std::string s = trim(raw);
    T v{};
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (!s.empty() && *b == '+') ++b;  // from_chars refuses a leading '+'
    auto res = std::from_chars(b, e, v);
    if (s.empty() || res.ec != std::errc() || res.ptr != e) {
        throw ValueError(what + ": '" + std::string(raw) + "' is not " + kind);
    }
    if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(v)) throw ValueError(what + ": '" + std::string(raw) + "' is not finite");
    }
    return v;
}
}  // namespace

float parseFloat(std::string_view s, const std::string& what) {
    return parseNumber<float>(s, what, "a number");
}
double parseDouble(std::string_view s, const std::string& what) {
    return parseNumber<double>(s, what, "a number");
}
long long parseInt(std::string_view s, const std::string& what) {
    return parseNumber<long long>(s, what, "an integer");
}

bool parseBool(std::string_view raw, const std::string& what) {
    std::string s = toLower(trim(raw));
    if (s == "true" || s == "1" || s == "on" || s == "yes") return true;
    if (s == "false" || s == "0" || s == "off" || s == "no") return false;
    throw ValueError(what + ": '" + std::string(raw) + "' is not a boolean (use true or false)");
}

std::vector<float> parseFloatList(std::string_view raw, const std::string& what) {
    std::vector<float> out;
    std::string cur;
    auto flush = [&] {
        if (!cur.empty()) out.push_back(parseFloat(cur, what));
        cur.clear();
    };
    for (char c : raw) {
        if (c == ' ' || c == '\t' || c == ',' || c == '\n' || c == '\r') flush();
        else cur += c;
    }
    flush();
    return out;
}

std::vector<float> parseFloats(std::string_view raw, std::size_t n, const std::string& what) {
    auto out = parseFloatList(raw, what);
    if (out.size() != n) {
        throw ValueError(what + ": expected " + std::to_string(n) + " numbers, got " +
                         std::to_string(out.size()) + " in '" + std::string(raw) + "'");
    }
    return out;
}

glm::vec3 parseVec3(std::string_view s, const std::string& what) {
    auto v = parseFloats(s, 3, what);
    return {v[0], v[1], v[2]};
}
glm::vec4 parseVec4(std::string_view s, const std::string& what) {
    auto v = parseFloats(s, 4, what);
    return {v[0], v[1], v[2], v[3]};
}

std::vector<std::pair<std::string, std::string>> parseKeyValues(
    std::string_view s, const std::vector<std::string>& allowed, const std::string& what) {
    std::vector<std::pair<std::string, std::string>> out;
    for (auto& part : split(s, ';')) {
        std::string p = trim(part);
        if (p.empty()) continue;
        auto eq = p.find('=');
        if (eq == std::string::npos)
            throw ValueError(what + ": '" + p + "' is not key=value");
        std::string key = trim(p.substr(0, eq));
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
            throw ValueError(what + ": unknown key '" + key + "' (allowed: " + join(allowed, ", ") + ")");
        out.emplace_back(key, trim(p.substr(eq + 1)));
    }
    return out;
}

}  // namespace lucent
