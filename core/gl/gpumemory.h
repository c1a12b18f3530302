#pragma once
// Process-wide estimate of GPU memory held by Texture*/Buffer objects, so the evaluator can
// report per-processor deltas.
#include <cstdint>

namespace lucent {

/// Bytes currently allocated by live Texture1D/2D/3D and Buffer objects.
std::int64_t gpuBytesAllocated();

namespace detail {
void addGpuBytes(std::int64_t delta);
}

}  // namespace lucent
