#pragma once
// Helpers shared by the volume readers: error messages that name the file and line, header
// tokenizing, overflow-safe size checks done before any allocation, raw and gzip data loading.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/io/volumeio.h"
#include "core/volume.h"

namespace lucent::io {

/// Largest accepted size along one axis; GL 3D textures are far smaller in practice.
constexpr long long kMaxAxis = 65536;

/// Where an error happened: "path", "path:line" or "path:line: field 'name'".
struct Where {
    Where(std::string p, int l = 0, std::string f = {}) : path(std::move(p)), line(l), field(std::move(f)) {}
    std::string path;
    int line = 0;
    std::string field;
    std::string str() const;
};

[[noreturn]] void fail(const Where& w, const std::string& msg);
[[noreturn]] inline void fail(const std::string& path, const std::string& msg) { fail(Where{path}, msg); }

std::string trim(std::string_view s);
std::string toLower(std::string_view s);
/// Splits on whitespace (and commas, when withCommas), dropping empty tokens.
std::vector<std::string> splitWords(std::string_view s, bool withCommas = false);
/// Strict parsing: the whole token must be a number, else fail names it.
long long parseInteger(const Where& w, const std::string& token);
double parseReal(const Where& w, const std::string& token);
/// "true"/"false"/"1"/"0"/"yes"/"no", case-insensitive.
bool parseBool(const Where& w, const std::string& token);

/// Reads a text header line by line without slurping the (possibly huge, binary) file,
/// tracking the byte offset just past each line so attached data can be located.
class HeaderReader {
public:
    explicit HeaderReader(const std::string& path);
    /// Next line without its "\n" or "\r\n"; false at end of file.
    bool next(std::string& line);
    int lineNumber() const { return line_; }
    /// Byte offset of the first byte after the last line returned.
    std::uint64_t offset() const { return offset_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::ifstream in_;
    int line_ = 0;
    std::uint64_t offset_ = 0;
};

/// Converts a parsed spacing to float: false unless it is positive and finite as a float
/// (1e39 would become infinity and 1e-50 zero; found by tests/fuzz/fuzz_dat).
bool spacingToFloat(double s, float& out);
/// The rule spacingToFloat enforces, for messages.
constexpr const char* kSpacingRule = "must be positive and finite in single precision (up to 3.4e38)";

/// Scalar types as stored on disk; some are converted on load (see storageType).
enum class DiskType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };
std::size_t diskTypeSize(DiskType t);
const char* diskTypeName(DiskType t);
/// The voxel type a disk type is loaded as: int8 -> int16 (exact), uint32/int32/float64 ->
/// float32 (nearest float, exact up to 2^24), others unchanged.
VoxelType storageType(DiskType t);

/// a*b, or false on std::size_t overflow.
bool checkedMul(std::size_t a, std::size_t b, std::size_t& out);

/// Validates dims (each 1..kMaxAxis) and returns the byte count of dims * typeSize, failing
/// (naming w) when it overflows or exceeds maxBytes (0: the host memory budget). Call before
/// allocating anything.
std::size_t checkedVolumeBytes(const Where& w, const std::vector<long long>& dims,
                               std::size_t typeSize, std::size_t maxBytes);

/// Size of a file, failing with "<header>: <what> '<file>' not found" when it is missing.
std::uint64_t dataFileSize(const std::string& headerPath, const std::string& what,
                           const std::string& file);

/// Resolves a data file name relative to the folder of its header.
std::string resolveRelative(const std::string& headerPath, const std::string& file);

/// Fails unless `file` exists and holds `bytes` bytes from `offset` on; a short file fails
/// with "expected N bytes, found M".
void checkRaw(const std::string& headerPath, const std::string& file, std::uint64_t offset,
              std::size_t bytes);
/// Fails unless the gzip/zlib data from `offset` of `file` on is large enough to inflate to
/// `bytes` bytes (deflate expands at most 1032:1), so a tiny file cannot make a reader
/// allocate a huge volume that it would only find truncated later.
void checkCompressedCapacity(const std::string& headerPath, const std::string& file,
                             std::uint64_t offset, std::uint64_t bytes);
/// Reads exactly `bytes` bytes at `offset` of `file` into dst, after checkRaw.
void readRaw(const std::string& headerPath, const std::string& file, std::uint64_t offset,
             std::size_t bytes, void* dst);

/// Decompresses the gzip or zlib stream that starts at `offset` of `file`, discards the first
/// `skip` decompressed bytes, and fills exactly `bytes` bytes of dst; a stream that ends early
/// fails with "expected N bytes, found M" (decompressed).
void readGzip(const std::string& headerPath, const std::string& file, std::uint64_t offset,
              std::uint64_t skip, std::size_t bytes, void* dst);

/// gzip-compresses a buffer (for writers and tests).
std::vector<std::uint8_t> gzipCompress(const void* data, std::size_t bytes);

bool hostIsLittleEndian();
/// Reverses the bytes of each of the `count` elements of size elemSize in place.
void swapBytes(void* data, std::size_t count, std::size_t elemSize);

/// Builds a volume from disk-typed samples: validates dims (3 values) and the byte counts on
/// disk and in memory (failing at sizeField), calls `check(diskBytes)` (data file present and
/// long enough), only then allocates, once, and lets `load(dst, bytes)`
/// fill the disk bytes (directly into the volume when no conversion is needed), swaps bytes
/// when fileLittleEndian differs from the host, and converts. Source is set to sizeField.path.
std::shared_ptr<Volume> loadVolume(
    const Where& sizeField, const std::vector<long long>& dims, DiskType type, bool fileLittleEndian,
    glm::vec3 spacing, std::size_t maxBytes, const std::function<void(std::size_t bytes)>& check,
    const std::function<void(void* dst, std::size_t bytes)>& load);

/// The format readers behind readVolume; path is known to exist.
std::shared_ptr<Volume> readDat(const std::string& path, const VolumeReadOptions& opts);
std::shared_ptr<Volume> readNrrd(const std::string& path, const VolumeReadOptions& opts);
std::shared_ptr<Volume> readNifti(const std::string& path, const VolumeReadOptions& opts);
std::shared_ptr<Volume> readMhd(const std::string& path, const VolumeReadOptions& opts);

}  // namespace lucent::io
