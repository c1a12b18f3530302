// Volume readers: each format round-trips small files written here, and bad inputs fail
// with messages naming the file, the line or field and, for short data, the byte counts.
#include <gtest/gtest.h>

#include <nifti/nifti1.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/io/readerutil.h"
#include "core/io/volumeio.h"

namespace fs = std::filesystem;

namespace lucent {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <class T>
Bytes toBytes(const std::vector<T>& v, bool bigEndian = false) {
    Bytes b(v.size() * sizeof(T));
    std::memcpy(b.data(), v.data(), b.size());
    if (bigEndian == io::hostIsLittleEndian()) io::swapBytes(b.data(), v.size(), sizeof(T));
    return b;
}

Bytes operator+(Bytes a, const Bytes& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

Bytes textBytes(const std::string& s) { return Bytes(s.begin(), s.end()); }

/// 4x3x2 ramp: value i + 10 j + 100 k (offset/scaled per test).
template <class T>
std::vector<T> ramp(double scale = 1.0, double offset = 0.0) {
    std::vector<T> v;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i) v.push_back(static_cast<T>((i + 10 * j + 100 * k) * scale + offset));
    return v;
}

void expectRamp(const Volume& v, double scale = 1.0, double offset = 0.0) {
    ASSERT_EQ(v.dims(), glm::ivec3(4, 3, 2));
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i)
                ASSERT_DOUBLE_EQ(v.voxel(i, j, k), (i + 10 * j + 100 * k) * scale + offset) << i << "," << j << "," << k;
}

class VolumeIO : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("lucent-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + info->name());
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    std::string write(const std::string& name, const Bytes& data) {
        fs::path full = dir_ / name;
        fs::create_directories(full.parent_path());
        std::string p = full.string();
        std::ofstream out(p, std::ios::binary);
        out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
        return p;
    }
    std::string write(const std::string& name, const std::string& text) { return write(name, textBytes(text)); }

    /// readVolume must fail; the message starts with the path and contains every part.
    void expectError(const std::string& path, std::initializer_list<std::string> parts,
                     const VolumeReadOptions& opts = {}) {
        try {
            readVolume(path, opts);
            ADD_FAILURE() << "no error reading " << path;
        } catch (const VolumeIOError& e) {
            std::string m = e.what();
            EXPECT_EQ(m.rfind(path, 0), 0u) << "message does not start with the path: " << m;
            for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "missing '" << p << "' in: " << m;
        }
    }

    fs::path dir_;
};

// ---------------------------------------------------------------------------------------------
// Dispatch

TEST_F(VolumeIO, NonexistentFile) { expectError((dir_ / "nope.nrrd").string(), {"file not found"}); }

TEST_F(VolumeIO, UnknownExtension) {
    std::string p = write("x.vtk", "hello");
    expectError(p, {"unknown volume file extension", ".nrrd", ".nii.gz"});
}

TEST_F(VolumeIO, ExtensionsListed) {
    auto ext = volumeFileExtensions();
    for (const char* e : {".dat", ".nrrd", ".nhdr", ".nii", ".nii.gz", ".mhd"})
        EXPECT_NE(std::find(ext.begin(), ext.end(), e), ext.end()) << e;
}

// ---------------------------------------------------------------------------------------------
// Voreen .dat

TEST_F(VolumeIO, DatRoundTripUInt8) {
    write("v.raw", toBytes(ramp<std::uint8_t>()));
    std::string p = write("v.dat",
                          "ObjectFileName: v.raw\nTaggedFileName: ---\nResolution: 4 3 2\n"
                          "SliceThickness: 0.5 1 2.25\nFormat: UCHAR\nNbrTags: 0\nObjectType: TEXTURE_VOLUME_OBJECT\n"
                          "ObjectModel: I\nGridType: EQUIDISTANT\n");
    auto v = readVolume(p);
    EXPECT_EQ(v->type(), VoxelType::UInt8);
    EXPECT_EQ(v->spacing(), glm::vec3(0.5f, 1.0f, 2.25f));
    EXPECT_EQ(v->source(), p);
    expectRamp(*v);
}

TEST_F(VolumeIO, DatTypes) {
    write("s.raw", toBytes(ramp<std::int16_t>(-3.0)));
    auto s = readVolume(write("s.dat", "ObjectFileName: s.raw\r\nResolution: 4 3 2\r\nFormat: SHORT\r\n"));
    EXPECT_EQ(s->type(), VoxelType::Int16);
    EXPECT_EQ(s->spacing(), glm::vec3(1.0f));
    expectRamp(*s, -3.0);

    write("u.raw", toBytes(ramp<std::uint16_t>(300.0)));
    auto u = readVolume(write("u.dat", "ObjectFileName:\tu.raw\nResolution:\t4 3 2\nFormat:\tUSHORT\n"));
    EXPECT_EQ(u->type(), VoxelType::UInt16);
    expectRamp(*u, 300.0);

    write("f.raw", toBytes(ramp<float>(0.25, -1.0)));
    auto f = readVolume(write("f.dat", "ObjectFileName: f.raw\nResolution: 4 3 2\nFormat: FLOAT\n"));
    EXPECT_EQ(f->type(), VoxelType::Float32);
    expectRamp(*f, 0.25, -1.0);

    write("c.raw", toBytes(ramp<std::int8_t>(-0.5)));
    auto c = readVolume(write("c.dat", "ObjectFileName: c.raw\nResolution: 4 3 2\nFormat: CHAR\n"));
    EXPECT_EQ(c->type(), VoxelType::Int16);  // int8 widened
    EXPECT_EQ(c->voxel(3, 2, 1), static_cast<double>(static_cast<std::int8_t>(-0.5 * 123)));
}

TEST_F(VolumeIO, DatMissingRaw) {
    std::string p = write("m.dat", "ObjectFileName: gone.raw\nResolution: 4 3 2\nFormat: UCHAR\n");
    expectError(p, {"data file", "gone.raw", "not found"});
}

TEST_F(VolumeIO, DatTruncatedRaw) {
    Bytes b = toBytes(ramp<std::uint16_t>());
    b.pop_back();
    write("t.raw", b);
    std::string p = write("t.dat", "ObjectFileName: t.raw\nResolution: 4 3 2\nFormat: USHORT\n");
    expectError(p, {"truncated", "expected 48 bytes", "found 47"});
}

TEST_F(VolumeIO, DatAbsurdDimsRefusedBeforeAllocation) {
    write("a.raw", Bytes(16));
    std::string p = write("a.dat", "ObjectFileName: a.raw\nResolution: 100000 100000 100000\nFormat: UCHAR\n");
    auto t0 = std::chrono::steady_clock::now();
    expectError(p, {":2: field 'Resolution'", "100000", "exceeds the maximum of 65536"});
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));

    // Each axis legal, total beyond the budget.
    std::string q = write("b.dat", "ObjectFileName: a.raw\nResolution: 65536 65536 65536\nFormat: FLOAT\n");
    expectError(q, {"field 'Resolution'", "1125899906842624 bytes", "more than the limit"});
    VolumeReadOptions small;
    small.maxBytes = 100;
    std::string r = write("c.dat", "ObjectFileName: a.raw\nResolution: 8 8 8\nFormat: UCHAR\n");
    expectError(r, {"field 'Resolution'", "512 bytes", "limit of 100"}, small);
}

TEST_F(VolumeIO, DatZeroAndNegativeDims) {
    write("a.raw", Bytes(16));
    expectError(write("z.dat", "ObjectFileName: a.raw\nResolution: 0 4 4\nFormat: UCHAR\n"),
                {":2: field 'Resolution'", "size 0 must be positive"});
    expectError(write("n.dat", "Format: UCHAR\nResolution: 4 -3 4\nObjectFileName: a.raw\n"),
                {":2: field 'Resolution'", "size -3 must be positive"});
    expectError(write("c.dat", "ObjectFileName: a.raw\nResolution: 4 4\nFormat: UCHAR\n"),
                {":2: field 'Resolution'", "expected 3 values, found 2"});
    expectError(write("x.dat", "ObjectFileName: a.raw\nResolution: 4 four 4\nFormat: UCHAR\n"),
                {":2: field 'Resolution'", "expected an integer, found 'four'"});
}

TEST_F(VolumeIO, DatUnknownFormatAndMalformed) {
    write("a.raw", Bytes(64));
    expectError(write("f.dat", "ObjectFileName: a.raw\nResolution: 4 4 4\n\nFormat: COMPLEX\n"),
                {":4: field 'Format': unknown format 'COMPLEX'"});
    expectError(write("g.dat", "ObjectFileName: a.raw\nthis is not a field\nFormat: UCHAR\n"),
                {":2: expected 'Key: value'"});
    expectError(write("h.dat", "ObjectFileName: a.raw\nResolution: 4 4 4\n"), {"missing field 'Format'"});
    expectError(write("i.dat", "ObjectFileName: a.raw\nResolution: 4 4 4\nFormat: UCHAR\nObjectModel: RGBA\n"),
                {":4: field 'ObjectModel'", "'RGBA'"});
    expectError(write("j.dat", "ObjectFileName: a.raw\nResolution: 4 4 4\nFormat: UCHAR\nSliceThickness: 1 0 1\n"),
                {":4: field 'SliceThickness'", "must be positive"});
}

// ---------------------------------------------------------------------------------------------
// NRRD

TEST_F(VolumeIO, NrrdAttachedRawLittle) {
    std::string header =
        "NRRD0004\n# a comment\ntype: short\ndimension: 3\nsizes: 4 3 2\nspacings: 0.5 0.75 3\n"
        "encoding: raw\nendian: little\ncontent:=free text\n\n";
    std::string p = write("a.nrrd", textBytes(header) + toBytes(ramp<std::int16_t>(-7.0)));
    auto v = readVolume(p);
    EXPECT_EQ(v->type(), VoxelType::Int16);
    EXPECT_EQ(v->spacing(), glm::vec3(0.5f, 0.75f, 3.0f));
    EXPECT_EQ(v->source(), p);
    expectRamp(*v, -7.0);
}

TEST_F(VolumeIO, NrrdBigEndian) {
    std::string h16 = "NRRD0004\ntype: unsigned short\ndimension: 3\nsizes: 4 3 2\nencoding: raw\nendian: big\n\n";
    auto u = readVolume(write("u.nrrd", textBytes(h16) + toBytes(ramp<std::uint16_t>(257.0), true)));
    EXPECT_EQ(u->type(), VoxelType::UInt16);
    expectRamp(*u, 257.0);

    std::string hf = "NRRD0005\ntype: float\ndimension: 3\nsizes: 4 3 2\nencoding: raw\nendian: big\n\n";
    auto f = readVolume(write("f.nrrd", textBytes(hf) + toBytes(ramp<float>(-0.125, 3.0), true)));
    EXPECT_EQ(f->type(), VoxelType::Float32);
    expectRamp(*f, -0.125, 3.0);

    std::string hd = "NRRD0004\ntype: double\ndimension: 3\nsizes: 4 3 2\nencoding: raw\nendian: big\n\n";
    auto d = readVolume(write("d.nrrd", textBytes(hd) + toBytes(ramp<double>(0.5), true)));
    EXPECT_EQ(d->type(), VoxelType::Float32);  // float64 narrowed
    expectRamp(*d, 0.5);
}

TEST_F(VolumeIO, NrrdGzipAttached) {
    Bytes raw = toBytes(ramp<std::uint16_t>(11.0), true);
    Bytes gz = io::gzipCompress(raw.data(), raw.size());
    std::string h = "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 4 3 2\nencoding: gzip\nendian: big\n\n";
    auto v = readVolume(write("g.nrrd", textBytes(h) + gz));
    EXPECT_EQ(v->type(), VoxelType::UInt16);
    expectRamp(*v, 11.0);
}

TEST_F(VolumeIO, NrrdGzipTruncated) {
    Bytes raw = toBytes(ramp<std::uint16_t>());
    Bytes gz = io::gzipCompress(raw.data(), raw.size() - 6);  // a complete stream, 6 bytes short
    std::string h = "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 4 3 2\nencoding: gz\nendian: little\n\n";
    expectError(write("g.nrrd", textBytes(h) + gz), {"truncated", "expected 48 bytes", "found 42"});

    Bytes full = io::gzipCompress(raw.data(), raw.size());
    full.resize(full.size() / 2);  // a cut stream
    expectError(write("h.nrrd", textBytes(h) + full), {"truncated", "expected 48 bytes"});
}

TEST_F(VolumeIO, NrrdDetachedRawWithByteSkip) {
    write("d.raw", Bytes(5, 0xEE) + toBytes(ramp<std::uint8_t>()));
    std::string p = write("d.nhdr",
                          "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\n"
                          "space directions: (0,2,0) (3,0,0) (0,0,-0.5)\nencoding: raw\n"
                          "data file: d.raw\nbyte skip: 5\n");
    auto v = readVolume(p);
    EXPECT_EQ(v->type(), VoxelType::UInt8);
    EXPECT_EQ(v->spacing(), glm::vec3(2.0f, 3.0f, 0.5f));
    expectRamp(*v);

    std::string q = write("e.nhdr",
                          "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n"
                          "datafile: d.raw\nbyte skip: -1\n");
    expectRamp(*readVolume(q));
}

TEST_F(VolumeIO, NrrdDetachedGzipAndLineSkip) {
    Bytes raw = toBytes(ramp<float>(1.5));
    Bytes gz = io::gzipCompress(raw.data(), raw.size());
    write("sub/g.raw.gz", textBytes("junk line\nsecond\n") + gz);
    std::string p = write("g.nhdr",
                          "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 3 2\nencoding: gzip\n"
                          "endian: little\nline skip: 2\ndata file: sub/g.raw.gz\n");
    auto v = readVolume(p);
    EXPECT_EQ(v->type(), VoxelType::Float32);
    expectRamp(*v, 1.5);
}

TEST_F(VolumeIO, NrrdFourDimensionalScalar) {
    std::string h = "NRRD0004\ntype: int\ndimension: 4\nsizes: 1 4 3 2\nspacings: nan 1 2 3\n"
                    "encoding: raw\nendian: little\n\n";
    auto v = readVolume(write("f.nrrd", textBytes(h) + toBytes(ramp<std::int32_t>(-1000.0))));
    EXPECT_EQ(v->type(), VoxelType::Float32);  // int32 loaded as float32
    EXPECT_EQ(v->spacing(), glm::vec3(1.0f, 2.0f, 3.0f));
    expectRamp(*v, -1000.0);

    std::string h2 = "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1 4 3 2\n"
                     "space directions: none (1,0,0) (0,1,0) (0,0,4)\nencoding: raw\n\n";
    auto w = readVolume(write("g.nrrd", textBytes(h2) + toBytes(ramp<std::uint8_t>())));
    EXPECT_EQ(w->spacing(), glm::vec3(1.0f, 1.0f, 4.0f));

    std::string h3 = "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 3 4 3 2\nencoding: raw\n\n";
    expectError(write("h.nrrd", textBytes(h3) + Bytes(72)), {":4: field 'sizes'", "first size of 1"});
}

TEST_F(VolumeIO, NrrdErrors) {
    write("x.raw", Bytes(24));
    expectError(write("t.nhdr", "NRRD0004\ndimension: 3\ntype: complex\nsizes: 4 3 2\nencoding: raw\ndata file: x.raw\n"),
                {":3: field 'type': unknown type 'complex'"});
    expectError(write("m.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nencoding: raw\ndata file: missing.raw\n"),
                {"data file", "missing.raw", "not found"});
    expectError(write("s.nhdr", "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 4 3 2\nencoding: raw\ndata file: x.raw\n"),
                {"truncated", "expected 48 bytes", "found 24"});
    expectError(write("k.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n"
                                "data file: x.raw\nbyte skip: 4\n"),
                {"truncated", "expected 24 bytes after skipping 4", "found 20"});
    expectError(write("a.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 100000 100000 100000\n"
                                "encoding: raw\ndata file: x.raw\n"),
                {":4: field 'sizes'", "exceeds the maximum of 65536"});
    expectError(write("z.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 0 2\nencoding: raw\ndata file: x.raw\n"),
                {":4: field 'sizes'", "size 0 must be positive"});
    expectError(write("d.nhdr", "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 4 3\nencoding: raw\ndata file: x.raw\n"),
                {":3: field 'dimension'", "not supported"});
    expectError(write("b.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n"),
                {"missing field 'data file'"});
    expectError(write("e.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nencoding: bzip2\ndata file: x.raw\n"),
                {":5: field 'encoding'", "'bzip2' not supported"});
    expectError(write("n.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nendian: middle\n"
                                "encoding: raw\ndata file: x.raw\n"),
                {":5: field 'endian'", "'middle'"});
    expectError(write("l.nhdr", "NRRD0004\ntype: uchar\nno separator here\n"),
                {":3: expected 'field: value'"});
    expectError(write("q.nhdr", "NRRD0004\ntype: uchar\nsizes: 4 3 2\nencoding: raw\ndata file: x.raw\n"),
                {"missing field 'dimension'"});
    expectError(write("g.nrrd", "PNG\nstuff\n"), {":1: not a NRRD file"});
    expectError(write("h.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n"),
                {"blank line"});
}

// ---------------------------------------------------------------------------------------------
// MetaImage

TEST_F(VolumeIO, MhdRoundTrip) {
    write("m.raw", toBytes(ramp<std::int16_t>(-2.0)));
    std::string p = write("m.mhd",
                          "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 0.5 0.25 4\n"
                          "ElementType = MET_SHORT\nElementByteOrderMSB = False\nElementDataFile = m.raw\n");
    auto v = readVolume(p);
    EXPECT_EQ(v->type(), VoxelType::Int16);
    EXPECT_EQ(v->spacing(), glm::vec3(0.5f, 0.25f, 4.0f));
    EXPECT_EQ(v->source(), p);
    expectRamp(*v, -2.0);
}

TEST_F(VolumeIO, MhdLocalBigEndianAndElementSize) {
    std::string h = "NDims = 3\nDimSize = 4 3 2\nElementSize = 2 2 2\nElementType = MET_FLOAT\n"
                    "BinaryDataByteOrderMSB = True\nElementDataFile = LOCAL\n";
    auto v = readVolume(write("l.mha", textBytes(h) + toBytes(ramp<float>(0.5, -4.0), true)));
    EXPECT_EQ(v->type(), VoxelType::Float32);
    EXPECT_EQ(v->spacing(), glm::vec3(2.0f));
    expectRamp(*v, 0.5, -4.0);

    std::string h2 = "NDims = 3\nDimSize = 4 3 2\nElementType = MET_USHORT\nElementByteOrderMSB = True\n"
                     "ElementDataFile = LOCAL\n";
    auto u = readVolume(write("u.mhd", textBytes(h2) + toBytes(ramp<std::uint16_t>(99.0), true)));
    EXPECT_EQ(u->type(), VoxelType::UInt16);
    expectRamp(*u, 99.0);
}

TEST_F(VolumeIO, MhdCompressedAndHeaderSize) {
    Bytes raw = toBytes(ramp<std::uint8_t>());
    Bytes gz = io::gzipCompress(raw.data(), raw.size());
    write("c.zraw", gz);
    auto v = readVolume(write("c.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n"
                                       "CompressedData = True\nCompressedDataSize = " + std::to_string(gz.size()) +
                                       "\nElementDataFile = c.zraw\n"));
    expectRamp(*v);

    write("s.raw", Bytes(7, 1) + raw);
    expectRamp(*readVolume(write("s.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n"
                                          "HeaderSize = 7\nElementDataFile = s.raw\n")));
    expectRamp(*readVolume(write("e.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n"
                                          "HeaderSize = -1\nElementDataFile = s.raw\n")));
}

TEST_F(VolumeIO, MhdErrors) {
    write("x.raw", Bytes(24));
    expectError(write("t.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_COMPLEX\nElementDataFile = x.raw\n"),
                {":3: field 'ElementType': unknown type 'MET_COMPLEX'"});
    expectError(write("n.mhd", "NDims = 2\nDimSize = 4 3\nElementType = MET_UCHAR\nElementDataFile = x.raw\n"),
                {":1: field 'NDims'", "not supported"});
    expectError(write("a.mhd", "NDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_UCHAR\n"
                               "ElementDataFile = x.raw\n"),
                {":2: field 'DimSize'", "exceeds the maximum of 65536"});
    expectError(write("z.mhd", "NDims = 3\nDimSize = 4 3 -2\nElementType = MET_UCHAR\nElementDataFile = x.raw\n"),
                {":2: field 'DimSize'", "size -2 must be positive"});
    expectError(write("m.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\nElementDataFile = nothere.raw\n"),
                {"nothere.raw", "not found"});
    expectError(write("s.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_FLOAT\nElementDataFile = x.raw\n"),
                {"truncated", "expected 96 bytes", "found 24"});
    expectError(write("l.mhd", "NDims = 3\nDimSize 4 3 2\n"), {":2: expected 'Key = Value'"});
    expectError(write("f.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n"), {"missing field 'ElementDataFile'"});
    expectError(write("c.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\nElementNumberOfChannels = 3\n"
                               "ElementDataFile = x.raw\n"),
                {":4: field 'ElementNumberOfChannels'"});
    expectError(write("b.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\nCompressedData = maybe\n"
                               "ElementDataFile = x.raw\n"),
                {":4: field 'CompressedData'", "'maybe'"});
}

// ---------------------------------------------------------------------------------------------
// NIfTI-1

struct NiftiSpec {
    int dims[4] = {3, 4, 3, 2};  // dim[0..3]
    short datatype = DT_INT16;
    short bitpix = 16;
    float pixdim[3] = {1.0f, 1.0f, 1.0f};
    float slope = 0.0f, inter = 0.0f;
    int dim4 = 1;
    bool bigEndian = false;
};

/// A single-file .nii: 348-byte header, 4-byte empty extension flag, data at 352.
Bytes niftiFile(const NiftiSpec& s, const Bytes& data) {
    nifti_1_header h;
    std::memset(&h, 0, sizeof h);
    static_assert(sizeof(nifti_1_header) == 348);
    h.sizeof_hdr = 348;
    h.dim[0] = static_cast<short>(s.dims[0]);
    for (int a = 1; a <= 3; ++a) h.dim[a] = static_cast<short>(s.dims[a]);
    for (int a = 4; a < 8; ++a) h.dim[a] = 1;
    h.dim[4] = static_cast<short>(s.dim4);
    h.datatype = s.datatype;
    h.bitpix = s.bitpix;
    h.pixdim[0] = 1.0f;
    for (int a = 0; a < 3; ++a) h.pixdim[a + 1] = s.pixdim[a];
    h.vox_offset = 352.0f;
    h.scl_slope = s.slope;
    h.scl_inter = s.inter;
    h.xyzt_units = NIFTI_UNITS_MM;
    std::memcpy(h.magic, "n+1\0", 4);
    if (s.bigEndian) {
        io::swapBytes(&h.sizeof_hdr, 1, 4);
        io::swapBytes(h.dim, 8, 2);
        io::swapBytes(&h.datatype, 1, 2);
        io::swapBytes(&h.bitpix, 1, 2);
        io::swapBytes(h.pixdim, 8, 4);
        io::swapBytes(&h.vox_offset, 1, 4);
        io::swapBytes(&h.scl_slope, 1, 4);
        io::swapBytes(&h.scl_inter, 1, 4);
        io::swapBytes(&h.xyzt_units, 1, 1);
    }
    Bytes out(reinterpret_cast<const std::uint8_t*>(&h), reinterpret_cast<const std::uint8_t*>(&h) + 348);
    out.resize(352, 0);
    return out + data;
}

TEST_F(VolumeIO, NiftiInt16RoundTrip) {
    NiftiSpec s;
    s.pixdim[0] = 0.9f;
    s.pixdim[1] = 1.1f;
    s.pixdim[2] = 2.5f;
    std::string p = write("a.nii", niftiFile(s, toBytes(ramp<std::int16_t>(-5.0))));
    auto v = readVolume(p);
    EXPECT_EQ(v->type(), VoxelType::Int16);
    EXPECT_EQ(v->spacing(), glm::vec3(0.9f, 1.1f, 2.5f));
    EXPECT_EQ(v->source(), p);
    expectRamp(*v, -5.0);
}

TEST_F(VolumeIO, NiftiBigEndianAndGzip) {
    NiftiSpec s;
    s.datatype = DT_UINT16;
    s.bigEndian = true;
    auto v = readVolume(write("b.nii", niftiFile(s, toBytes(ramp<std::uint16_t>(200.0), true))));
    EXPECT_EQ(v->type(), VoxelType::UInt16);
    expectRamp(*v, 200.0);

    NiftiSpec g;
    g.datatype = DT_UINT8;
    g.bitpix = 8;
    Bytes file = niftiFile(g, toBytes(ramp<std::uint8_t>()));
    auto u = readVolume(write("g.nii.gz", io::gzipCompress(file.data(), file.size())));
    EXPECT_EQ(u->type(), VoxelType::UInt8);
    expectRamp(*u);
}

TEST_F(VolumeIO, NiftiConversions) {
    NiftiSpec i8;
    i8.datatype = DT_INT8;
    i8.bitpix = 8;
    auto a = readVolume(write("i8.nii", niftiFile(i8, toBytes(ramp<std::int8_t>(-1.0)))));
    EXPECT_EQ(a->type(), VoxelType::Int16);
    EXPECT_EQ(a->voxel(3, 2, 1), double(std::int8_t(-123)));

    NiftiSpec f64;
    f64.datatype = DT_FLOAT64;
    f64.bitpix = 64;
    auto b = readVolume(write("f64.nii", niftiFile(f64, toBytes(ramp<double>(0.75, 0.5)))));
    EXPECT_EQ(b->type(), VoxelType::Float32);
    expectRamp(*b, 0.75, 0.5);

    NiftiSpec i32;
    i32.datatype = DT_INT32;
    i32.bitpix = 32;
    auto c = readVolume(write("i32.nii", niftiFile(i32, toBytes(ramp<std::int32_t>(100000.0)))));
    EXPECT_EQ(c->type(), VoxelType::Float32);
    expectRamp(*c, 100000.0);
}

TEST_F(VolumeIO, NiftiScaling) {
    NiftiSpec s;
    s.datatype = DT_UINT8;
    s.bitpix = 8;
    s.slope = 2.0f;
    s.inter = -10.0f;
    auto v = readVolume(write("s.nii", niftiFile(s, toBytes(ramp<std::uint8_t>()))));
    EXPECT_EQ(v->type(), VoxelType::Float32);
    expectRamp(*v, 2.0, -10.0);

    s.slope = 1.0f;  // trivial scaling keeps the stored type
    s.inter = 0.0f;
    auto w = readVolume(write("t.nii", niftiFile(s, toBytes(ramp<std::uint8_t>()))));
    EXPECT_EQ(w->type(), VoxelType::UInt8);
}

TEST_F(VolumeIO, NiftiErrors) {
    NiftiSpec s;
    Bytes data = toBytes(ramp<std::int16_t>());
    Bytes shortData(data.begin(), data.end() - 10);
    expectError(write("t.nii", niftiFile(s, shortData)), {"truncated", "expected 48 bytes after skipping 352", "found 38"});

    Bytes file = niftiFile(s, shortData);
    expectError(write("t.nii.gz", io::gzipCompress(file.data(), file.size())),
                {"truncated", "expected 48 bytes", "found 38"});

    NiftiSpec rgb;
    rgb.datatype = DT_RGB24;
    rgb.bitpix = 24;
    expectError(write("r.nii", niftiFile(rgb, Bytes(72))), {"field 'datatype'", "unsupported datatype 128"});

    NiftiSpec big;
    big.dims[1] = big.dims[2] = big.dims[3] = 32000;
    auto t0 = std::chrono::steady_clock::now();
    expectError(write("big.nii", niftiFile(big, data)), {"field 'dim'", "more than the limit"});
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));

    NiftiSpec four;
    four.dims[0] = 4;
    four.dim4 = 3;
    expectError(write("f.nii", niftiFile(four, data)), {"field 'dim'", "dim[4] = 3"});

    expectError(write("junk.nii", std::string(400, 'x')), {"not a readable NIfTI-1 file"});
    expectError(write("tiny.nii", std::string(20, 'x')), {"not a readable NIfTI-1 file"});
}

TEST_F(VolumeIO, NiftiRealTemplate) {
    const std::string path = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!fs::exists(path)) GTEST_SKIP() << path << " not installed (Debian package mricron-data)";
    auto v = readVolume(path);
    EXPECT_EQ(v->dims(), glm::ivec3(181, 217, 181));
    EXPECT_EQ(v->type(), VoxelType::UInt8);
    EXPECT_NEAR(v->spacing().x, 1.0f, 1e-5f);
    EXPECT_NEAR(v->spacing().y, 1.0f, 1e-5f);
    EXPECT_NEAR(v->spacing().z, 1.0f, 1e-5f);
    glm::dvec2 r = v->valueRange();
    EXPECT_LT(r.x, r.y);  // a real brain, not an empty volume
}

}  // namespace
}  // namespace lucent
