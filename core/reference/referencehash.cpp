#include "core/reference/referencehash.h"

#include <cstring>

namespace lucent {

namespace {

constexpr std::uint64_t kP1 = 0x9E3779B185EBCA87ull;
constexpr std::uint64_t kP2 = 0xC2B2AE3D27D4EB4Full;
constexpr std::uint64_t kP3 = 0x165667B19E3779F9ull;
constexpr std::uint64_t kP4 = 0x85EBCA77C2B2AE63ull;

inline std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }

inline std::uint64_t load64(const unsigned char* p) {
    std::uint64_t w;
    std::memcpy(&w, p, sizeof w);
    return w;
}

// One lane step: lane = rotl(lane + w P2, 31) P1.
inline std::uint64_t round(std::uint64_t lane, std::uint64_t w) {
    return rotl(lane + w * kP2, 31) * kP1;
}

// SplitMix64 finalizer: every input bit affects every output bit.
inline std::uint64_t avalanche(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBull;
    x ^= x >> 31;
    return x;
}

}  // namespace

std::uint64_t hashBytes(const void* data, std::size_t size, std::uint64_t seed) {
    const auto* p = static_cast<const unsigned char*>(data);
    const unsigned char* end = p + size;
    std::uint64_t h;
    if (size >= 32) {
        std::uint64_t l0 = seed + kP1 + kP2, l1 = seed + kP2, l2 = seed, l3 = seed - kP1;
        for (; end - p >= 32; p += 32) {
            l0 = round(l0, load64(p));
            l1 = round(l1, load64(p + 8));
            l2 = round(l2, load64(p + 16));
            l3 = round(l3, load64(p + 24));
        }
        h = rotl(l0, 1) + rotl(l1, 7) + rotl(l2, 12) + rotl(l3, 18);
        for (std::uint64_t l : {l0, l1, l2, l3}) h = (h ^ round(0, l)) * kP1 + kP4;
    } else {
        h = seed + kP3;
    }
    h += static_cast<std::uint64_t>(size);
    for (; end - p >= 8; p += 8) h = rotl(h ^ round(0, load64(p)), 27) * kP1 + kP4;
    for (; p < end; ++p) h = rotl(h ^ (std::uint64_t(*p) * kP3), 11) * kP1;
    return avalanche(h);
}

std::string hashToHex(std::uint64_t h) {
    static const char* digits = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 15; i >= 0; --i, h >>= 4) s[std::size_t(i)] = digits[h & 15];
    return s;
}

}  // namespace lucent
