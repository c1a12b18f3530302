#pragma once
// Invalidation levels, ordered by the cost of what they trigger (after Voreen):
// a request only ever raises a processor's level, and evaluation brings it back to Valid.
namespace lucent {

enum class InvalidationLevel : int {
    Valid = 0,
    InvalidResult = 1,      // re-run process() with the same resources
    InvalidParameters = 2,  // uniforms or other cheap state changed, then re-run
    InvalidProgram = 3,     // shader defines changed: rebuild the program, then re-run
    InvalidPorts = 4,       // connections changed: re-check inputs and resources
};

inline InvalidationLevel maxLevel(InvalidationLevel a, InvalidationLevel b) {
    return static_cast<int>(a) >= static_cast<int>(b) ? a : b;
}
const char* invalidationLevelName(InvalidationLevel l);

}  // namespace lucent
