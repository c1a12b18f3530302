// NRRD (teem's "nearly raw raster data", http://teem.sourceforge.net/nrrd/format.html):
// attached .nrrd (data after the blank line ending the header) and detached .nhdr ("data file"
// relative to the header). Supported: dimension 3, or 4 with a first size of 1 (a scalar
// "component" axis); encodings raw and gzip/gz; endian little/big (little when absent);
// "byte skip" (-1 = data at the end, raw only; for gzip it skips decompressed bytes, as teem
// does) and "line skip". Spacing from "spacings" or the lengths of the "space directions".
// Types int8 load as int16; uint32/int32/float64 as float32; 64-bit integers are refused.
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

DiskType parseNrrdType(const Where& w, const std::string& v) {
    static const std::map<std::string, DiskType> kTypes = {
        {"uchar", DiskType::UInt8},          {"unsigned char", DiskType::UInt8},
        {"uint8", DiskType::UInt8},          {"uint8_t", DiskType::UInt8},
        {"signed char", DiskType::Int8},     {"int8", DiskType::Int8},
        {"int8_t", DiskType::Int8},          {"short", DiskType::Int16},
        {"short int", DiskType::Int16},      {"signed short", DiskType::Int16},
        {"signed short int", DiskType::Int16}, {"int16", DiskType::Int16},
        {"int16_t", DiskType::Int16},        {"ushort", DiskType::UInt16},
        {"unsigned short", DiskType::UInt16}, {"unsigned short int", DiskType::UInt16},
        {"uint16", DiskType::UInt16},        {"uint16_t", DiskType::UInt16},
        {"int", DiskType::Int32},            {"signed int", DiskType::Int32},
        {"int32", DiskType::Int32},          {"int32_t", DiskType::Int32},
        {"uint", DiskType::UInt32},          {"unsigned int", DiskType::UInt32},
        {"uint32", DiskType::UInt32},        {"uint32_t", DiskType::UInt32},
        {"float", DiskType::Float32},        {"double", DiskType::Float64},
    };
    // Collapse runs of spaces so "unsigned  short" matches.
    std::string key;
    for (const auto& t : splitWords(toLower(v))) key += (key.empty() ? "" : " ") + t;
    auto it = kTypes.find(key);
    if (it == kTypes.end())
        fail(w, "unknown type '" + v + "' (uchar, signed char, short, ushort, int, uint, float, double)");
    return it->second;
}

std::string canonicalField(const std::string& name) {
    std::string n = toLower(name);
    static const std::map<std::string, std::string> kAliases = {
        {"datafile", "data file"}, {"byteskip", "byte skip"}, {"lineskip", "line skip"},
        {"spacedirections", "space directions"}, {"spacedimension", "space dimension"},
    };
    auto it = kAliases.find(n);
    return it == kAliases.end() ? n : it->second;
}

/// Splits a "space directions" value into per-axis items: "(x,y,z)" or "none".
std::vector<std::string> directionItems(const Where& w, const std::string& v) {
    std::vector<std::string> items;
    std::size_t i = 0;
    while (i < v.size()) {
        if (std::isspace(static_cast<unsigned char>(v[i]))) {
            ++i;
        } else if (v[i] == '(') {
            auto close = v.find(')', i);
            if (close == std::string::npos) fail(w, "missing ')' in '" + v + "'");
            items.push_back(v.substr(i, close - i + 1));
            i = close + 1;
        } else {
            auto end = i;
            while (end < v.size() && !std::isspace(static_cast<unsigned char>(v[end]))) ++end;
            std::string tok = v.substr(i, end - i);
            if (toLower(tok) != "none") fail(w, "expected '(x,y,z)' or 'none', found '" + tok + "'");
            items.push_back("none");
            i = end;
        }
    }
    return items;
}

double vectorLength(const Where& w, const std::string& item) {
    auto comps = splitWords(item.substr(1, item.size() - 2), true);
    if (comps.empty()) fail(w, "empty vector '" + item + "'");
    double sum = 0.0;
    for (const auto& c : comps) {
        double x = parseReal(w, c);
        sum += x * x;
    }
    return std::sqrt(sum);
}

/// Offset just past `lines` newlines counted from `offset` in `file`.
std::uint64_t skipLines(const std::string& headerPath, const std::string& file, std::uint64_t offset,
                        long long lines) {
    if (lines <= 0) return offset;
    dataFileSize(headerPath, "data file", file);
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset));
    std::streambuf* sb = in.rdbuf();
    for (long long n = 0; n < lines;) {
        int c = sb->sbumpc();
        if (c == std::char_traits<char>::eof())
            fail(headerPath, "data file '" + file + "' ends before the " + std::to_string(lines) +
                                 " lines of 'line skip'");
        ++offset;
        if (c == '\n') ++n;
    }
    return offset;
}

}  // namespace

std::shared_ptr<Volume> readNrrd(const std::string& path, const VolumeReadOptions& opts) {
    HeaderReader reader(path);
    std::string line;
    if (!reader.next(line) || line.size() != 8 || line.compare(0, 7, "NRRD000") != 0 || line[7] < '1' ||
        line[7] > '9')
        fail(Where{path, 1}, "not a NRRD file: expected the magic 'NRRD000X', found '" + line.substr(0, 40) + "'");

    std::map<std::string, Field> fields;
    bool blankLine = false;
    while (reader.next(line)) {
        if (trim(line).empty()) {
            blankLine = true;
            break;
        }
        if (line[0] == '#') continue;
        Where w{path, reader.lineNumber()};
        if (line.find(":=") != std::string::npos && line.find(": ") > line.find(":=")) continue;  // key/value pair
        auto sep = line.find(": ");
        if (sep == std::string::npos || sep == 0)
            fail(w, "expected 'field: value' or 'key:=value', found '" + line.substr(0, 60) + "'");
        fields[canonicalField(trim(line.substr(0, sep)))] = Field{trim(line.substr(sep + 2)), w.line};
    }
    const std::uint64_t headerEnd = reader.offset();

    auto where = [&](const std::string& key) {
        auto it = fields.find(key);
        return Where{path, it == fields.end() ? 0 : it->second.line, key};
    };
    auto require = [&](const std::string& key) -> const std::string& {
        auto it = fields.find(key);
        if (it == fields.end()) fail(path, "missing field '" + key + "'");
        return it->second.value;
    };

    DiskType type = parseNrrdType(where("type"), require("type"));

    long long dimension = parseInteger(where("dimension"), require("dimension"));
    if (dimension != 3 && dimension != 4)
        fail(where("dimension"), "dimension " + std::to_string(dimension) +
                                     " not supported (3, or 4 with a first size of 1)");

    Where sizesW = where("sizes");
    std::vector<long long> sizes;
    for (const auto& t : splitWords(require("sizes"))) sizes.push_back(parseInteger(sizesW, t));
    if (static_cast<long long>(sizes.size()) != dimension)
        fail(sizesW, "expected " + std::to_string(dimension) + " values, found " + std::to_string(sizes.size()));
    const int first = dimension == 4 ? 1 : 0;  // leading axis dropped when 4-D
    if (dimension == 4 && sizes[0] != 1)
        fail(sizesW, "4-D data needs a first size of 1 (scalar voxels), found " + std::to_string(sizes[0]));
    std::vector<long long> dims(sizes.begin() + first, sizes.end());

    glm::vec3 spacing(1.0f);
    if (fields.count("space directions")) {
        Where w = where("space directions");
        auto items = directionItems(w, fields["space directions"].value);
        if (static_cast<long long>(items.size()) != dimension)
            fail(w, "expected " + std::to_string(dimension) + " entries, found " + std::to_string(items.size()));
        for (int a = 0; a < 3; ++a) {
            const std::string& item = items[first + a];
            if (item == "none") fail(w, "axis " + std::to_string(first + a) + " needs a direction, found 'none'");
            double len = vectorLength(w, item);
            if (!spacingToFloat(len, spacing[a]))
                fail(w, "direction '" + item + "': its length " + kSpacingRule);
        }
    } else if (fields.count("spacings")) {
        Where w = where("spacings");
        auto toks = splitWords(fields["spacings"].value);
        if (static_cast<long long>(toks.size()) != dimension)
            fail(w, "expected " + std::to_string(dimension) + " values, found " + std::to_string(toks.size()));
        for (int a = 0; a < 3; ++a) {
            double s = parseReal(w, toks[first + a]);
            // NRRD writes "nan" for axes without spacing; those keep 1.
            if (std::isnan(s)) continue;
            if (!spacingToFloat(s, spacing[a])) fail(w, "spacing '" + toks[first + a] + "' " + kSpacingRule);
        }
    }

    std::string encoding = toLower(require("encoding"));
    bool gzip = false;
    if (encoding == "gzip" || encoding == "gz") gzip = true;
    else if (encoding != "raw")
        fail(where("encoding"), "encoding '" + fields["encoding"].value + "' not supported (raw, gzip)");

    bool little = true;
    if (fields.count("endian")) {
        std::string e = toLower(fields["endian"].value);
        if (e == "big") little = false;
        else if (e != "little") fail(where("endian"), "expected 'little' or 'big', found '" + fields["endian"].value + "'");
    }

    long long byteSkip = 0;
    if (fields.count("byte skip")) {
        byteSkip = parseInteger(where("byte skip"), fields["byte skip"].value);
        if (byteSkip < -1) fail(where("byte skip"), "must be -1 or more, found " + std::to_string(byteSkip));
        if (byteSkip == -1 && gzip) fail(where("byte skip"), "-1 (data at the end) is only valid for raw encoding");
    }
    long long lineSkip = 0;
    if (fields.count("line skip")) {
        lineSkip = parseInteger(where("line skip"), fields["line skip"].value);
        if (lineSkip < 0) fail(where("line skip"), "must be 0 or more, found " + std::to_string(lineSkip));
    }

    std::string dataFile;
    std::uint64_t start = 0;
    if (fields.count("data file")) {
        const std::string& v = fields["data file"].value;
        auto toks = splitWords(v);
        if (toks.empty()) fail(where("data file"), "empty file name");
        if (toks[0] == "LIST" || (toks.size() > 1 && toks[0].find('%') != std::string::npos))
            fail(where("data file"), "multi-file data ('" + v + "') not supported");
        dataFile = resolveRelative(path, v);
    } else {
        if (toLower(path).size() >= 5 && toLower(path).substr(toLower(path).size() - 5) == ".nhdr")
            fail(path, "missing field 'data file' (a .nhdr header is detached)");
        if (!blankLine) fail(path, "header ends without the blank line that precedes attached data");
        dataFile = path;
        start = headerEnd;
    }

    return loadVolume(
        sizesW, dims, type, little, spacing, opts.maxBytes,
        [&](std::size_t bytes) {
            start = skipLines(path, dataFile, start, lineSkip);
            if (gzip) {
                // "byte skip" counts decompressed bytes, which must be inflated too.
                std::uint64_t skip = static_cast<std::uint64_t>(byteSkip);
                std::uint64_t total = bytes + skip < skip ? ~std::uint64_t(0) : bytes + skip;
                checkCompressedCapacity(path, dataFile, start, total);
            } else if (byteSkip == -1) {
                std::uint64_t size = dataFileSize(path, "data file", dataFile);
                if (size < start + bytes)
                    fail(path, "data file '" + dataFile + "' is truncated: expected " + std::to_string(bytes) +
                                   " bytes, found " + std::to_string(size > start ? size - start : 0));
                start = size - bytes;
            } else {
                start += static_cast<std::uint64_t>(byteSkip);
                checkRaw(path, dataFile, start, bytes);
            }
        },
        [&](void* dst, std::size_t bytes) {
            if (gzip) readGzip(path, dataFile, start, static_cast<std::uint64_t>(byteSkip), bytes, dst);
            else readRaw(path, dataFile, start, bytes, dst);
        });
}

}  // namespace lucent::io
