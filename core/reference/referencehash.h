#pragma once
// A 64-bit content hash for cache keys (not cryptographic).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace lucent {

/// Hashes `size` bytes. Four 64-bit lanes consume 32-byte blocks,
///   lane_i = rotl(lane_i + w_i * P2, 31) * P1,
/// the lanes are merged with rotations, the tail is folded in word by word and byte by byte,
/// and a SplitMix64 finalizer (x ^= x >> 30; x *= C1; x ^= x >> 27; x *= C2; x ^= x >> 31)
/// spreads every input bit over the result (the scheme of xxHash64, written from its idea).
/// Words are read in host byte order: the value is stable on one machine, which is all a
/// local cache needs. Throughput is several GB/s, so whole volumes are hashed on every call.
std::uint64_t hashBytes(const void* data, std::size_t size, std::uint64_t seed = 0);
inline std::uint64_t hashString(std::string_view s, std::uint64_t seed = 0) {
    return hashBytes(s.data(), s.size(), seed);
}
/// 16 lowercase hexadecimal digits.
std::string hashToHex(std::uint64_t h);

}  // namespace lucent
