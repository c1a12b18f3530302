#pragma once
// Exact, locale-independent number formatting and strict parsing, shared by properties,
// the XML format and the CLI. Formatting uses the shortest representation that reads back
// to the same value, which is what makes network files round-trip byte for byte.
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

std::string formatFloat(float v);
std::string formatDouble(double v);
std::string formatVec(const glm::vec2& v);
std::string formatVec(const glm::vec3& v);
std::string formatVec(const glm::vec4& v);
/// Sizes in messages: "181x217x181", "512x512".
std::string formatSize(const glm::ivec3& d);
std::string formatSize(const glm::ivec2& d);

/// Strict parsers: the whole string (trimmed) must be a number. Throw ValueError naming
/// `what` (e.g. "property 'rc.samplingRate'") and the offending text.
float parseFloat(std::string_view s, const std::string& what);
double parseDouble(std::string_view s, const std::string& what);
long long parseInt(std::string_view s, const std::string& what);
bool parseBool(std::string_view s, const std::string& what);
/// Any number of whitespace- or comma-separated floats.
std::vector<float> parseFloatList(std::string_view s, const std::string& what);
/// N whitespace- or comma-separated floats.
std::vector<float> parseFloats(std::string_view s, std::size_t n, const std::string& what);
glm::vec3 parseVec3(std::string_view s, const std::string& what);
glm::vec4 parseVec4(std::string_view s, const std::string& what);

/// "key=value;key=value" (whitespace around keys and values ignored, empty parts skipped).
/// Throws ValueError for a part without '=' or a key outside `allowed`.
std::vector<std::pair<std::string, std::string>> parseKeyValues(
    std::string_view s, const std::vector<std::string>& allowed, const std::string& what);

std::string trim(std::string_view s);
std::vector<std::string> split(std::string_view s, char sep);
std::string join(const std::vector<std::string>& parts, const std::string& sep);
/// Appends s unless `list` already holds it (messages repeated by every frame, said once).
void appendUnique(std::vector<std::string>& list, const std::string& s);
std::string toLower(std::string_view s);

}  // namespace lucent
