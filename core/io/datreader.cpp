// Voreen .dat headers: "Key: value" lines naming a headerless .raw file, for example
//   ObjectFileName: head.raw
//   Resolution:     256 256 128
//   SliceThickness: 1 1 2
//   Format:         UCHAR
//   ObjectModel:    I
// Raw data is little-endian (as Voreen writes it on x86). Formats: UCHAR, USHORT, USHORT_12
// (12 bits in 16), SHORT, FLOAT; CHAR is loaded as int16, UINT/INT/DOUBLE as float32.
// Other keys (TaggedFileName, ObjectType, GridType, NbrTags, ...) are ignored.
#include <cctype>
#include <cmath>
#include <map>

#include "core/io/readerutil.h"

namespace lucent::io {

namespace {

struct Field {
    std::string value;
    int line = 0;
};

DiskType parseDatFormat(const Where& w, const std::string& v) {
    static const std::map<std::string, DiskType> kFormats = {
        {"UCHAR", DiskType::UInt8},   {"CHAR", DiskType::Int8},       {"USHORT", DiskType::UInt16},
        {"USHORT_12", DiskType::UInt16}, {"SHORT", DiskType::Int16},  {"UINT", DiskType::UInt32},
        {"INT", DiskType::Int32},     {"FLOAT", DiskType::Float32},   {"DOUBLE", DiskType::Float64},
    };
    std::string key;
    for (char c : v) key += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    auto it = kFormats.find(key);
    if (it == kFormats.end())
        fail(w, "unknown format '" + v + "' (UCHAR, CHAR, USHORT, USHORT_12, SHORT, UINT, INT, FLOAT, DOUBLE)");
    return it->second;
}

}  // namespace

std::shared_ptr<Volume> readDat(const std::string& path, const VolumeReadOptions& opts) {
    HeaderReader reader(path);
    std::map<std::string, Field> fields;  // lower-case key
    std::string line;
    while (reader.next(line)) {
        std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        auto colon = t.find(':');
        if (colon == std::string::npos || colon == 0)
            fail(Where{path, reader.lineNumber()}, "expected 'Key: value', found '" + t + "'");
        fields[toLower(trim(t.substr(0, colon)))] = Field{trim(t.substr(colon + 1)), reader.lineNumber()};
    }
    auto require = [&](const char* key, const char* name) -> const Field& {
        auto it = fields.find(key);
        if (it == fields.end() || it->second.value.empty()) fail(path, std::string("missing field '") + name + "'");
        return it->second;
    };

    const Field& res = require("resolution", "Resolution");
    Where resW{path, res.line, "Resolution"};
    std::vector<long long> dims;
    for (const auto& tok : splitWords(res.value)) dims.push_back(parseInteger(resW, tok));
    if (dims.size() != 3) fail(resW, "expected 3 values, found " + std::to_string(dims.size()));

    const Field& fmt = require("format", "Format");
    DiskType type = parseDatFormat(Where{path, fmt.line, "Format"}, fmt.value);

    glm::vec3 spacing(1.0f);
    if (auto it = fields.find("slicethickness"); it != fields.end()) {
        Where w{path, it->second.line, "SliceThickness"};
        auto toks = splitWords(it->second.value);
        if (toks.size() != 3) fail(w, "expected 3 values, found " + std::to_string(toks.size()));
        for (int a = 0; a < 3; ++a) {
            double s = parseReal(w, toks[a]);
            if (!spacingToFloat(s, spacing[a])) fail(w, "spacing '" + toks[a] + "' " + kSpacingRule);
        }
    }
    if (auto it = fields.find("objectmodel"); it != fields.end() && toLower(it->second.value) != "i")
        fail(Where{path, it->second.line, "ObjectModel"},
             "unsupported object model '" + it->second.value + "' (only scalar 'I')");

    const Field& obj = require("objectfilename", "ObjectFileName");
    std::string raw = resolveRelative(path, obj.value);
    return loadVolume(resW, dims, type, true, spacing, opts.maxBytes,
                      [&](std::size_t bytes) { checkRaw(path, raw, 0, bytes); },
                      [&](void* dst, std::size_t bytes) { readRaw(path, raw, 0, bytes, dst); });
}

}  // namespace lucent::io
