// MetaImage (ITK MetaIO, https://itk.org/Wiki/ITK/MetaIO/Documentation): "Key = Value" lines
// ending with ElementDataFile, which names a raw file relative to the header or is LOCAL
// (data follows that line, as in .mha). Supported: NDims 3, one channel, binary data,
// ElementByteOrderMSB / BinaryDataByteOrderMSB, HeaderSize (-1 = data at the end),
// CompressedData True (zlib stream). MET_CHAR loads as int16; MET_UINT/MET_INT/MET_DOUBLE as
// float32. Keys are matched case-insensitively; unknown keys are ignored.
#include <cmath>
#include <map>

#include "core/io/readerutil.h"

namespace lucent::io {

namespace {

struct Field {
    std::string name;  // as written, for messages
    std::string value;
    int line = 0;
};

DiskType parseMetType(const Where& w, const std::string& v) {
    static const std::map<std::string, DiskType> kTypes = {
        {"MET_UCHAR", DiskType::UInt8},   {"MET_CHAR", DiskType::Int8},   {"MET_USHORT", DiskType::UInt16},
        {"MET_SHORT", DiskType::Int16},   {"MET_UINT", DiskType::UInt32}, {"MET_INT", DiskType::Int32},
        {"MET_FLOAT", DiskType::Float32}, {"MET_DOUBLE", DiskType::Float64},
    };
    auto it = kTypes.find(v);
    if (it == kTypes.end())
        fail(w, "unknown type '" + v +
                    "' (MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, MET_INT, MET_FLOAT, MET_DOUBLE)");
    return it->second;
}

}  // namespace

std::shared_ptr<Volume> readMhd(const std::string& path, const VolumeReadOptions& opts) {
    HeaderReader reader(path);
    std::map<std::string, Field> fields;  // lower-case key
    std::string line;
    bool sawDataFile = false;
    while (reader.next(line)) {
        std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        auto eq = t.find('=');
        if (eq == std::string::npos || eq == 0)
            fail(Where(path, reader.lineNumber()), "expected 'Key = Value', found '" + t.substr(0, 60) + "'");
        std::string name = trim(t.substr(0, eq));
        std::string key = toLower(name);
        fields[key] = Field{name, trim(t.substr(eq + 1)), reader.lineNumber()};
        // ElementDataFile ends the header; LOCAL data starts on the next byte.
        if (key == "elementdatafile") {
            sawDataFile = true;
            break;
        }
    }
    const std::uint64_t headerEnd = reader.offset();

    auto has = [&](const std::string& key) { return fields.count(key) != 0; };
    auto where = [&](const std::string& key, const std::string& name) {
        auto it = fields.find(key);
        return it == fields.end() ? Where(path, 0, name) : Where(path, it->second.line, it->second.name);
    };
    auto require = [&](const std::string& key, const std::string& name) -> const std::string& {
        auto it = fields.find(key);
        if (it == fields.end()) fail(path, "missing field '" + name + "'");
        return it->second.value;
    };
    auto boolField = [&](const std::string& key, const std::string& name, bool def) {
        return has(key) ? parseBool(where(key, name), fields[key].value) : def;
    };

    if (has("objecttype") && toLower(fields["objecttype"].value) != "image")
        fail(where("objecttype", "ObjectType"), "expected 'Image', found '" + fields["objecttype"].value + "'");

    Where ndimsW = where("ndims", "NDims");
    long long ndims = parseInteger(ndimsW, require("ndims", "NDims"));
    if (ndims != 3) fail(ndimsW, "NDims " + std::to_string(ndims) + " not supported (3)");

    Where dimW = where("dimsize", "DimSize");
    std::vector<long long> dims;
    for (const auto& tok : splitWords(require("dimsize", "DimSize"))) dims.push_back(parseInteger(dimW, tok));
    if (dims.size() != 3) fail(dimW, "expected 3 values, found " + std::to_string(dims.size()));

    DiskType type = parseMetType(where("elementtype", "ElementType"), require("elementtype", "ElementType"));

    if (has("elementnumberofchannels")) {
        Where w = where("elementnumberofchannels", "ElementNumberOfChannels");
        long long c = parseInteger(w, fields["elementnumberofchannels"].value);
        if (c != 1) fail(w, std::to_string(c) + " channels not supported (1)");
    }

    glm::vec3 spacing(1.0f);
    const char* spacingKey = has("elementspacing") ? "elementspacing" : has("elementsize") ? "elementsize" : nullptr;
    if (spacingKey) {
        Where w = where(spacingKey, spacingKey == std::string("elementspacing") ? "ElementSpacing" : "ElementSize");
        auto toks = splitWords(fields[spacingKey].value);
        if (toks.size() != 3) fail(w, "expected 3 values, found " + std::to_string(toks.size()));
        for (int a = 0; a < 3; ++a) {
            double s = parseReal(w, toks[a]);
            if (!spacingToFloat(s, spacing[a])) fail(w, "spacing '" + toks[a] + "' " + kSpacingRule);
        }
    }

    // Either key may carry the byte order; ElementByteOrderMSB wins when both are present.
    bool msb = boolField("binarydatabyteordermsb", "BinaryDataByteOrderMSB", false);
    msb = boolField("elementbyteordermsb", "ElementByteOrderMSB", msb);
    if (!boolField("binarydata", "BinaryData", true))
        fail(where("binarydata", "BinaryData"), "ASCII MetaImage data not supported");
    bool compressed = boolField("compresseddata", "CompressedData", false);

    long long headerSize = 0;
    if (has("headersize")) {
        Where w = where("headersize", "HeaderSize");
        headerSize = parseInteger(w, fields["headersize"].value);
        if (headerSize < -1) fail(w, "must be -1 or more, found " + std::to_string(headerSize));
        if (headerSize == -1 && compressed) fail(w, "-1 (data at the end) is not valid for compressed data");
    }

    if (!sawDataFile) fail(path, "missing field 'ElementDataFile'");
    Where fileW = where("elementdatafile", "ElementDataFile");
    const std::string& fileValue = fields["elementdatafile"].value;
    auto toks = splitWords(fileValue);
    if (toks.empty()) fail(fileW, "empty file name");
    std::string dataFile;
    std::uint64_t start = 0;
    if (toks[0] == "LOCAL") {
        dataFile = path;
        start = headerEnd;
    } else if (toks[0] == "LIST" || (toks.size() > 1 && toks[0].find('%') != std::string::npos)) {
        fail(fileW, "multi-file data ('" + fileValue + "') not supported");
    } else {
        dataFile = resolveRelative(path, fileValue);
    }

    return loadVolume(
        dimW, dims, type, !msb, spacing, opts.maxBytes,
        [&](std::size_t bytes) {
            std::uint64_t size = dataFileSize(path, "data file", dataFile);
            if (compressed) {
                start += static_cast<std::uint64_t>(headerSize);
                if (start > size) fail(path, "data file '" + dataFile + "' is shorter than its HeaderSize");
                checkCompressedCapacity(path, dataFile, start, bytes);
            } else if (headerSize == -1) {
                if (size < start + bytes)
                    fail(path, "data file '" + dataFile + "' is truncated: expected " + std::to_string(bytes) +
                                   " bytes, found " + std::to_string(size > start ? size - start : 0));
                start = size - bytes;
            } else {
                start += static_cast<std::uint64_t>(headerSize);
                checkRaw(path, dataFile, start, bytes);
            }
        },
        [&](void* dst, std::size_t bytes) {
            if (compressed) readGzip(path, dataFile, start, 0, bytes, dst);
            else readRaw(path, dataFile, start, bytes, dst);
        });
}

}  // namespace lucent::io
