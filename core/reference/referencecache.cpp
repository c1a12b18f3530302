#include "core/reference/referencecache.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/error.h"
#include "core/fileutil.h"
#include "core/paths.h"
#include "core/reference/referencehash.h"
#include "core/strutil.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {

namespace {

constexpr char kMagic[8] = {'L', 'U', 'C', 'R', 'E', 'F', '\0', '\0'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::size_t kHeaderBytes = sizeof kMagic + 6 * sizeof(std::uint32_t);

void appendU32(std::string& out, std::uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    out.append(b, 4);
}

std::uint32_t readU32(const std::string& in, std::size_t offset) {
    std::uint32_t v;
    std::memcpy(&v, in.data() + offset, 4);
    return v;
}

std::string formatDVec(const glm::dvec4& v) {
    return formatDouble(v.x) + " " + formatDouble(v.y) + " " + formatDouble(v.z) + " " +
           formatDouble(v.w);
}

}  // namespace

std::filesystem::path referenceCacheDirectory() { return cacheDirectory("reference"); }

bool referenceCacheEnabled() {
    std::string v = environmentValue("LUCENT_NO_REFERENCE_CACHE");
    return v.empty() || v == "0";
}

std::uint64_t referenceVolumeHash(const Volume& volume) {
    return hashBytes(volume.data(), volume.byteSize(), 0x6c7563656e74ull);
}

void appendKeyLine(std::string& key, const char* name, const std::string& value) {
    key += name;
    key += '=';
    key += value;
    key += '\n';
}

std::string volumeKeyLines(const Volume& v) {
    std::string k;
    auto line = [&](const char* name, const std::string& value) { appendKeyLine(k, name, value); };
    glm::ivec3 d = v.dims();
    line("volume.dims", std::to_string(d.x) + " " + std::to_string(d.y) + " " + std::to_string(d.z));
    line("volume.type", voxelTypeName(v.type()));
    line("volume.spacing", formatVec(v.spacing()));
    std::string m;
    for (int c = 0; c < 4; ++c) m += (c ? " " : "") + formatVec(v.worldTransform()[c]);
    line("volume.world", m);
    glm::dvec2 r = v.dataRange();
    line("volume.dataRange", formatDouble(r.x) + " " + formatDouble(r.y));
    line("volume.shape", v.proceduralShape());
    line("volume.bytes", std::to_string(v.byteSize()));
    line("volume.hash", hashToHex(referenceVolumeHash(v)));
    return k;
}

std::string referenceCacheKey(const ReferenceScene& s) {
    std::string k;
    auto line = [&](const char* name, const std::string& value) { appendKeyLine(k, name, value); };
    line("model", std::to_string(kReferenceModelVersion));
    k += volumeKeyLines(s.volume);
    line("tf", transferFunctionToString(s.tf));
    line("camera", cameraToString(s.camera));
    line("size", std::to_string(s.size.x) + " " + std::to_string(s.size.y));
    line("samplingRate", formatDouble(s.samplingRate));
    line("background", formatDVec(s.background));
    line("shading", s.shading == ReferenceShadingMode::Phong ? "phong" : "none");
    if (s.shading == ReferenceShadingMode::Phong) {
        line("terms", std::string(s.phong.ambient ? "a" : "-") + (s.phong.diffuse ? "d" : "-") + (s.phong.specular ? "s" : "-"));
        line("ka", formatDouble(s.phong.ka));
        line("kd", formatDouble(s.phong.kd));
        line("ks", formatDouble(s.phong.ks));
        line("shininess", formatDouble(s.phong.shininess));
        line("light", lightToString(s.phong.light));
        line("gradientSource", s.gradientSource == ReferenceGradientSource::Alpha ? "alpha" : "data");
        line("gradientMode", s.gradientMode == ReferenceGradientMode::Central ? "central" : "analytic");
        if (s.shadows.mode != ReferenceShadowMode::None) {
            line("shadows", s.shadows.mode == ReferenceShadowMode::Opaque ? "opaque" : "alpha");
            if (s.shadows.mode == ReferenceShadowMode::Opaque)
                line("shadowThreshold", formatDouble(s.shadows.threshold));
            line("shadowBias", formatDouble(s.shadows.bias));
            line("shadowRate", formatDouble(s.shadows.rate));
        }
    }
    const ReferenceRayTracing& rt = s.rayTracing;
    if (rt.depth > 0) {
        line("rayTracing.depth", std::to_string(rt.depth));
        line("rayTracing.hit", (rt.iso ? "iso " : "opacity ") + formatDouble(rt.hitValue));
        line("rayTracing.rt", formatDouble(rt.reflectivity) + " " + formatDouble(rt.transmissivity));
        line("rayTracing.indices", formatDouble(rt.indexOutside) + " " + formatDouble(rt.indexInside));
        if (rt.environmentGradient) line("rayTracing.sky", formatDVec(rt.sky));
        for (const glm::dvec3& r : rt.indexRegions) line("rayTracing.region", formatDVec(glm::dvec4(r, 0.0)));
        line("rayTracing.gradient",
             std::string(s.gradientSource == ReferenceGradientSource::Alpha ? "alpha " : "data ") +
                 (s.gradientMode == ReferenceGradientMode::Central ? "central" : "analytic"));
    }
    return k;
}

std::filesystem::path referenceCacheFile(const std::filesystem::path& directory,
                                         const std::string& key) {
    return directory / (hashToHex(hashString(key)) + ".lref");
}

bool readReferenceCacheFile(const std::filesystem::path& file, const std::string& key,
                            glm::ivec2 size, Image& image) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        return false;
    std::size_t o = sizeof kMagic;
    std::uint32_t format = readU32(bytes, o), model = readU32(bytes, o + 4);
    std::uint32_t w = readU32(bytes, o + 8), h = readU32(bytes, o + 12);
    std::uint32_t channels = readU32(bytes, o + 16), keyLength = readU32(bytes, o + 20);
    if (format != kFormatVersion || model != kReferenceModelVersion || channels != 4 ||
        w != std::uint32_t(size.x) || h != std::uint32_t(size.y) || keyLength != key.size())
        return false;
    std::size_t count = std::size_t(w) * h * channels;
    if (bytes.size() != kHeaderBytes + keyLength + count * sizeof(float)) return false;
    if (bytes.compare(kHeaderBytes, keyLength, key) != 0) return false;
    Image img{int(w), int(h), int(channels)};
    std::memcpy(img.pixels.data(), bytes.data() + kHeaderBytes + keyLength, count * sizeof(float));
    for (float v : img.pixels)
        if (!std::isfinite(v)) return false;
    image = std::move(img);
    return true;
}

void writeReferenceCacheFile(const std::filesystem::path& file, const std::string& key,
                             const Image& image) {
    std::string out(kMagic, sizeof kMagic);
    appendU32(out, kFormatVersion);
    appendU32(out, kReferenceModelVersion);
    appendU32(out, std::uint32_t(image.width));
    appendU32(out, std::uint32_t(image.height));
    appendU32(out, std::uint32_t(image.channels));
    appendU32(out, std::uint32_t(key.size()));
    out += key;
    out.append(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size() * sizeof(float));
    writeFileAtomic(file, out);
}

ReferenceResult renderReferenceCached(const ReferenceScene& scene, const ReferenceProgress& progress) {
    validateReferenceScene(scene);
    ReferenceResult result;
    std::filesystem::path dir = referenceCacheDirectory();
    if (!referenceCacheEnabled() || dir.empty()) {
        result.image = renderReference(scene, progress);
        return result;
    }
    std::string key = referenceCacheKey(scene);
    result.cacheFile = referenceCacheFile(dir, key);
    auto hit = [&] {
        result.cacheHit = true;
        if (progress) progress(1.0);
        return result;
    };
    if (readReferenceCacheFile(result.cacheFile, key, scene.size, result.image)) return hit();
    // Before the one cache root, references lay in $LUCENT_CACHE_DIR itself: one found there
    // moves into its folder (a failed move only leaves it where it was).
    if (auto root = environmentValue("LUCENT_CACHE_DIR"); !root.empty()) {
        const std::filesystem::path legacy = std::filesystem::path(root) / result.cacheFile.filename();
        if (legacy != result.cacheFile && readReferenceCacheFile(legacy, key, scene.size, result.image)) {
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (!ec) std::filesystem::rename(legacy, result.cacheFile, ec);
            if (ec) result.cacheFile = legacy;
            return hit();
        }
    }
    result.image = renderReference(scene, progress);
    try {
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw Error(dir.string() + ": cannot create the cache folder: " + ec.message());
        writeReferenceCacheFile(result.cacheFile, key, result.image);
    } catch (const std::exception& e) {
        result.cacheWarning = e.what();
    }
    return result;
}

}  // namespace lucent
