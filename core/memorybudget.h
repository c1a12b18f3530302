#pragma once
// Memory budgets: how much host memory (volumes) and GPU memory (textures, buffers, render
// targets) Lucent may hold at once. Both are checked before allocating, so a hostile header or
// an oversized network gets an error naming what was being allocated, not an out-of-memory
// kill. Defaults come from the machine; `lucent run --memory-budget` / `--gpu-memory-budget`
// and the environment variables LUCENT_MEMORY_BUDGET / LUCENT_GPU_MEMORY_BUDGET override them.
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"

namespace lucent {

/// An allocation would exceed a budget. The message names what was being allocated, its size,
/// what is held already, the budget and how to raise it.
class MemoryBudgetError : public Error {
public:
    using Error::Error;
};

/// Physical memory of the machine (sysconf), 0 when unknown.
std::uint64_t physicalMemoryBytes();

/// Host budget: set by setHostMemoryBudget, else LUCENT_MEMORY_BUDGET, else half the
/// physical memory (8 GiB when that is unknown).
std::uint64_t hostMemoryBudget();
/// 0 restores the default.
void setHostMemoryBudget(std::uint64_t bytes);
/// GPU budget: set by setGpuMemoryBudget, else LUCENT_GPU_MEMORY_BUDGET, else the dedicated
/// memory the GL driver reported (setGpuMemoryReported), else the host budget's default
/// (llvmpipe keeps textures in host memory).
std::uint64_t gpuMemoryBudget();
void setGpuMemoryBudget(std::uint64_t bytes);
/// The GL context reports the device's dedicated memory (0: unknown).
void setGpuMemoryReported(std::uint64_t bytes);
/// Where each budget came from, for messages and --json: "--memory-budget",
/// "LUCENT_MEMORY_BUDGET", "half of physical memory", ...
std::string hostMemoryBudgetSource();
std::string gpuMemoryBudgetSource();

/// "512M", "2G", "1.5GiB", "64k", "65536" (bytes). Units are binary (K = 2^10, M = 2^20,
/// G = 2^30, T = 2^40), case-insensitive, with an optional "B" or "iB". Throws ValueError
/// naming `what` unless the size is positive and fits 64 bits.
std::uint64_t parseMemorySize(std::string_view text, const std::string& what);
/// "1.5 GiB", "512 MiB", "100 bytes".
std::string formatMemorySize(std::uint64_t bytes);

/// Bytes held by live host allocations that reserved them (Volume data).
std::int64_t hostBytesAllocated();
/// Reserves `bytes` of the host budget for `what` ("a 256x256x256 uint8 volume"), or throws
/// MemoryBudgetError when the bytes held plus these would exceed the budget.
void reserveHostBytes(std::uint64_t bytes, const std::string& what);
void releaseHostBytes(std::uint64_t bytes);
/// Throws MemoryBudgetError when gpuBytesAllocated() plus `bytes` would exceed the GPU
/// budget; `what` names the allocation ("a 2D texture 512x512 GL_RGBA32F").
void checkGpuAllocation(std::uint64_t bytes, const std::string& what);

}  // namespace lucent
