#include "core/io/readerutil.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>

#include <zlib.h>

#include "core/memorybudget.h"

namespace fs = std::filesystem;

namespace lucent::io {

std::string Where::str() const {
    std::string s = path;
    if (line > 0) s += ":" + std::to_string(line);
    if (!field.empty()) s += ": field '" + field + "'";
    return s;
}

void fail(const Where& w, const std::string& msg) { throw VolumeIOError(w.str() + ": " + msg); }

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return std::string(s.substr(b, e - b));
}

std::string toLower(std::string_view s) {
    std::string r(s);
    for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return r;
}

std::vector<std::string> splitWords(std::string_view s, bool withCommas) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
        bool sep = std::isspace(static_cast<unsigned char>(c)) || (withCommas && c == ',');
        if (sep) {
            if (!cur.empty()) out.push_back(std::move(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(std::move(cur));
    return out;
}

long long parseInteger(const Where& w, const std::string& token) {
    long long v = 0;
    const char* b = token.data();
    const char* e = b + token.size();
    if (b != e && *b == '+') ++b;
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range) fail(w, "integer '" + token + "' is out of range");
    if (ec != std::errc() || ptr != e || b == e) fail(w, "expected an integer, found '" + token + "'");
    return v;
}

double parseReal(const Where& w, const std::string& token) {
    double v = 0.0;
    const char* b = token.data();
    const char* e = b + token.size();
    if (b != e && *b == '+') ++b;
    auto [ptr, ec] = std::from_chars(b, e, v);
    // from_chars reports underflow (denormals) as out of range; only overflow is an error.
    if (ec == std::errc::result_out_of_range && std::isfinite(v) && ptr == e) return v;
    if (ec != std::errc() || ptr != e || b == e) fail(w, "expected a number, found '" + token + "'");
    return v;
}

bool parseBool(const Where& w, const std::string& token) {
    std::string t = toLower(token);
    if (t == "true" || t == "1" || t == "yes") return true;
    if (t == "false" || t == "0" || t == "no") return false;
    fail(w, "expected True or False, found '" + token + "'");
}

HeaderReader::HeaderReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) fail(path, "cannot open file");
}

bool HeaderReader::next(std::string& line) {
    // Headers are short; a "line" this long means we are reading binary data, and a header
    // this long is not one (the readers keep its fields in memory).
    constexpr std::size_t kMaxLine = 1 << 16;
    constexpr std::uint64_t kMaxHeader = 1 << 20;
    if (offset_ > kMaxHeader) fail(Where{path_, line_ + 1}, "header longer than 1 MiB (binary data in header?)");
    line.clear();
    std::streambuf* sb = in_.rdbuf();
    bool any = false;
    for (;;) {
        int c = sb->sbumpc();
        if (c == std::char_traits<char>::eof()) break;
        any = true;
        ++offset_;
        if (c == '\n') break;
        line += static_cast<char>(c);
        if (line.size() > kMaxLine) fail(Where{path_, line_ + 1}, "line too long (binary data in header?)");
    }
    if (!any) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_;
    return true;
}

bool spacingToFloat(double s, float& out) {
    // Range-check in double first: converting an out-of-range double to float is undefined.
    if (!(s > 0.0) || !(s <= double(std::numeric_limits<float>::max()))) return false;
    float f = static_cast<float>(s);
    if (!(f > 0.0f) || !std::isfinite(f)) return false;
    out = f;
    return true;
}

std::size_t diskTypeSize(DiskType t) {
    switch (t) {
        case DiskType::UInt8:
        case DiskType::Int8: return 1;
        case DiskType::UInt16:
        case DiskType::Int16: return 2;
        case DiskType::UInt32:
        case DiskType::Int32:
        case DiskType::Float32: return 4;
        case DiskType::Float64: return 8;
    }
    return 1;
}

const char* diskTypeName(DiskType t) {
    switch (t) {
        case DiskType::UInt8: return "uint8";
        case DiskType::Int8: return "int8";
        case DiskType::UInt16: return "uint16";
        case DiskType::Int16: return "int16";
        case DiskType::UInt32: return "uint32";
        case DiskType::Int32: return "int32";
        case DiskType::Float32: return "float32";
        case DiskType::Float64: return "float64";
    }
    return "?";
}

VoxelType storageType(DiskType t) {
    switch (t) {
        case DiskType::UInt8: return VoxelType::UInt8;
        case DiskType::Int8:
        case DiskType::Int16: return VoxelType::Int16;
        case DiskType::UInt16: return VoxelType::UInt16;
        case DiskType::UInt32:
        case DiskType::Int32:
        case DiskType::Float32:
        case DiskType::Float64: return VoxelType::Float32;
    }
    return VoxelType::Float32;
}

bool checkedMul(std::size_t a, std::size_t b, std::size_t& out) {
    if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a) return false;
    out = a * b;
    return true;
}

std::size_t checkedVolumeBytes(const Where& w, const std::vector<long long>& dims,
                               std::size_t typeSize, std::size_t maxBytes) {
    std::string shape;
    for (std::size_t a = 0; a < dims.size(); ++a) shape += (a ? "x" : "") + std::to_string(dims[a]);
    for (long long d : dims) {
        if (d < 1) fail(w, "size " + std::to_string(d) + " must be positive (" + shape + ")");
        if (d > kMaxAxis)
            fail(w, "size " + std::to_string(d) + " exceeds the maximum of " + std::to_string(kMaxAxis) +
                        " (" + shape + ")");
    }
    std::size_t bytes = typeSize;
    for (long long d : dims)
        if (!checkedMul(bytes, static_cast<std::size_t>(d), bytes))
            fail(w, shape + " voxels of " + std::to_string(typeSize) + " bytes overflow the address space");
    const bool budget = maxBytes == 0;
    const std::size_t limit = budget ? static_cast<std::size_t>(hostMemoryBudget()) : maxBytes;
    if (bytes > limit)
        fail(w, shape + " voxels of " + std::to_string(typeSize) + " bytes need " + std::to_string(bytes) +
                    " bytes, more than the limit of " + std::to_string(limit) +
                    (budget ? " (the memory budget, " + formatMemorySize(limit) + ", from " +
                                  hostMemoryBudgetSource() + "; raise it with --memory-budget or LUCENT_MEMORY_BUDGET)"
                            : std::string()));
    return bytes;
}

std::uint64_t dataFileSize(const std::string& headerPath, const std::string& what,
                           const std::string& file) {
    std::error_code ec;
    auto st = fs::status(file, ec);
    if (ec || !fs::exists(st)) fail(headerPath, what + " '" + file + "' not found");
    if (!fs::is_regular_file(st)) fail(headerPath, what + " '" + file + "' is not a regular file");
    std::uint64_t size = fs::file_size(file, ec);
    if (ec) fail(headerPath, "cannot read the size of " + what + " '" + file + "': " + ec.message());
    return size;
}

std::string resolveRelative(const std::string& headerPath, const std::string& file) {
    fs::path p(file);
    if (p.is_absolute()) return p.string();
    return (fs::path(headerPath).parent_path() / p).string();
}

void checkRaw(const std::string& headerPath, const std::string& file, std::uint64_t offset,
              std::size_t bytes) {
    std::uint64_t size = dataFileSize(headerPath, "data file", file);
    if (offset > size || size - offset < bytes) {
        std::uint64_t found = offset > size ? 0 : size - offset;
        std::string skip = offset ? " after skipping " + std::to_string(offset) : std::string();
        fail(headerPath, "data file '" + file + "' is truncated: expected " + std::to_string(bytes) +
                             " bytes" + skip + ", found " + std::to_string(found));
    }
}

void checkCompressedCapacity(const std::string& headerPath, const std::string& file,
                             std::uint64_t offset, std::uint64_t bytes) {
    // Deflate's largest expansion is 1032:1 (258-byte matches at about 2 bits each); the slack
    // covers gzip headers and trailers of concatenated members.
    constexpr std::uint64_t kMaxRatio = 1032;
    std::uint64_t size = dataFileSize(headerPath, "data file", file);
    std::uint64_t compressed = offset < size ? size - offset : 0;
    if (compressed > (std::numeric_limits<std::uint64_t>::max() - 4096) / kMaxRatio) return;
    if (bytes > compressed * kMaxRatio + 4096)
        fail(headerPath, "compressed data in '" + file + "' is too short: " + std::to_string(compressed) +
                             " bytes cannot inflate to the " + std::to_string(bytes) + " bytes the header claims");
}

void readRaw(const std::string& headerPath, const std::string& file, std::uint64_t offset,
             std::size_t bytes, void* dst) {
    checkRaw(headerPath, file, offset, bytes);
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(headerPath, "cannot open data file '" + file + "'");
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(static_cast<char*>(dst), static_cast<std::streamsize>(bytes));
    if (static_cast<std::size_t>(in.gcount()) != bytes)
        fail(headerPath, "data file '" + file + "': read error after " + std::to_string(in.gcount()) +
                             " of " + std::to_string(bytes) + " bytes");
}

void readGzip(const std::string& headerPath, const std::string& file, std::uint64_t offset,
              std::uint64_t skip, std::size_t bytes, void* dst) {
    std::uint64_t size = dataFileSize(headerPath, "data file", file);
    if (offset > size) fail(headerPath, "data file '" + file + "' is shorter than its data offset");
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(headerPath, "cannot open data file '" + file + "'");
    in.seekg(static_cast<std::streamoff>(offset));

    z_stream zs{};
    // 15 + 32: accept both gzip and zlib wrappers (NRRD writes gzip, MetaImage zlib).
    if (inflateInit2(&zs, 15 + 32) != Z_OK) fail(headerPath, "cannot initialise zlib");
    struct End {
        z_stream* z;
        ~End() { inflateEnd(z); }
    } end{&zs};

    std::vector<unsigned char> inBuf(1 << 18);
    std::vector<unsigned char> scratch(1 << 16);
    auto* out = static_cast<unsigned char*>(dst);
    std::uint64_t skipped = 0;
    std::size_t produced = 0;
    bool eof = false;
    bool streamEnd = false;
    auto truncated = [&]() {
        fail(headerPath, "gzip data in '" + file + "' is truncated: expected " + std::to_string(bytes) +
                             " bytes" + (skip ? " after skipping " + std::to_string(skip) : std::string()) +
                             ", found " + std::to_string(skipped < skip ? 0 : produced));
    };
    while (produced < bytes) {
        if (zs.avail_in == 0 && !eof) {
            in.read(reinterpret_cast<char*>(inBuf.data()), static_cast<std::streamsize>(inBuf.size()));
            zs.next_in = inBuf.data();
            zs.avail_in = static_cast<uInt>(in.gcount());
            eof = in.gcount() == 0 || !in;
        }
        if (streamEnd) {
            // Concatenated gzip members form one stream.
            inflateReset(&zs);
            streamEnd = false;
        }
        unsigned char* target;
        std::size_t room;
        if (skipped < skip) {
            target = scratch.data();
            room = static_cast<std::size_t>(std::min<std::uint64_t>(scratch.size(), skip - skipped));
        } else {
            target = out + produced;
            room = std::min<std::size_t>(bytes - produced, std::size_t(1) << 30);
        }
        zs.next_out = target;
        zs.avail_out = static_cast<uInt>(room);
        int rc = inflate(&zs, Z_NO_FLUSH);
        std::size_t got = room - zs.avail_out;
        if (skipped < skip) skipped += got;
        else produced += got;
        if (rc == Z_STREAM_END) {
            streamEnd = true;
            if (zs.avail_in == 0 && eof) break;
        } else if (rc == Z_BUF_ERROR) {
            if (zs.avail_in == 0 && eof) break;
        } else if (rc != Z_OK) {
            fail(headerPath, "gzip data in '" + file + "' is corrupt: " + (zs.msg ? zs.msg : "zlib error"));
        }
    }
    if (produced < bytes) truncated();
}

std::vector<std::uint8_t> gzipCompress(const void* data, std::size_t bytes) {
    z_stream zs{};
    if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error("gzipCompress: cannot initialise zlib");
    std::vector<std::uint8_t> out(deflateBound(&zs, static_cast<uLong>(bytes)));
    zs.next_in = const_cast<Bytef*>(static_cast<const Bytef*>(data));
    zs.avail_in = static_cast<uInt>(bytes);
    zs.next_out = out.data();
    zs.avail_out = static_cast<uInt>(out.size());
    int rc = deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    if (rc != Z_STREAM_END) throw std::runtime_error("gzipCompress: deflate failed");
    return out;
}

bool hostIsLittleEndian() { return std::endian::native == std::endian::little; }

void swapBytes(void* data, std::size_t count, std::size_t elemSize) {
    if (elemSize < 2) return;
    auto* p = static_cast<std::uint8_t*>(data);
    for (std::size_t i = 0; i < count; ++i, p += elemSize) std::reverse(p, p + elemSize);
}

namespace {

template <class From, class To>
void convertSamples(const void* src, void* dst, std::size_t n) {
    const From* s = static_cast<const From*>(src);
    To* d = static_cast<To*>(dst);
    for (std::size_t i = 0; i < n; ++i) d[i] = static_cast<To>(s[i]);
}

bool isNative(DiskType t) {
    return t == DiskType::UInt8 || t == DiskType::UInt16 || t == DiskType::Int16 || t == DiskType::Float32;
}

}  // namespace

std::shared_ptr<Volume> loadVolume(
    const Where& sizeField, const std::vector<long long>& dims, DiskType type, bool fileLittleEndian,
    glm::vec3 spacing, std::size_t maxBytes, const std::function<void(std::size_t bytes)>& check,
    const std::function<void(void* dst, std::size_t bytes)>& load) {
    if (dims.size() != 3) fail(sizeField, "expected 3 sizes, found " + std::to_string(dims.size()));
    std::size_t diskBytes = checkedVolumeBytes(sizeField, dims, diskTypeSize(type), maxBytes);
    VoxelType vt = storageType(type);
    checkedVolumeBytes(sizeField, dims, voxelTypeSize(vt), maxBytes);
    check(diskBytes);
    auto vol = std::make_shared<Volume>(glm::ivec3(dims[0], dims[1], dims[2]), vt, spacing);
    vol->setSource(sizeField.path);
    std::size_t n = vol->voxelCount();
    bool swap = fileLittleEndian != hostIsLittleEndian();
    if (isNative(type)) {
        load(vol->data(), diskBytes);
        if (swap) swapBytes(vol->data(), n, diskTypeSize(type));
        return vol;
    }
    std::vector<std::uint8_t> tmp(diskBytes);
    load(tmp.data(), diskBytes);
    if (swap) swapBytes(tmp.data(), n, diskTypeSize(type));
    switch (type) {
        case DiskType::Int8: convertSamples<std::int8_t, std::int16_t>(tmp.data(), vol->data(), n); break;
        case DiskType::UInt32: convertSamples<std::uint32_t, float>(tmp.data(), vol->data(), n); break;
        case DiskType::Int32: convertSamples<std::int32_t, float>(tmp.data(), vol->data(), n); break;
        case DiskType::Float64: convertSamples<double, float>(tmp.data(), vol->data(), n); break;
        default: break;
    }
    return vol;
}

}  // namespace lucent::io
