#include "core/memorybudget.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "core/gl/gpumemory.h"
#include "core/strutil.h"

namespace lucent {

namespace {

constexpr std::uint64_t kFallbackBudget = std::uint64_t(8) << 30;

std::atomic<std::uint64_t> g_hostBudget{0};      // 0: not set explicitly
std::atomic<std::uint64_t> g_gpuBudget{0};
std::atomic<std::uint64_t> g_gpuReported{0};
std::atomic<std::int64_t> g_hostBytes{0};

/// The value of an environment variable as a size, 0 when unset or empty. A malformed value
/// is an error: silently ignoring it would leave a batch job without the limit it asked for.
std::uint64_t envSize(const char* name) {
    const char* v = std::getenv(name);
    if (!v || !*v) return 0;
    return parseMemorySize(v, std::string("environment variable ") + name);
}

std::uint64_t defaultHostBudget() {
    std::uint64_t phys = physicalMemoryBytes();
    return phys ? phys / 2 : kFallbackBudget;
}

std::string budgetHint(const char* flag, const char* env) {
    return std::string("raise it with ") + flag + " or " + env;
}

}  // namespace

std::uint64_t physicalMemoryBytes() {
    long pages = ::sysconf(_SC_PHYS_PAGES);
    long size = ::sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || size <= 0) return 0;
    return std::uint64_t(pages) * std::uint64_t(size);
}

std::uint64_t hostMemoryBudget() {
    if (std::uint64_t b = g_hostBudget.load()) return b;
    if (std::uint64_t b = envSize("LUCENT_MEMORY_BUDGET")) return b;
    return defaultHostBudget();
}

void setHostMemoryBudget(std::uint64_t bytes) { g_hostBudget = bytes; }

std::uint64_t gpuMemoryBudget() {
    if (std::uint64_t b = g_gpuBudget.load()) return b;
    if (std::uint64_t b = envSize("LUCENT_GPU_MEMORY_BUDGET")) return b;
    if (std::uint64_t b = g_gpuReported.load()) return b;
    return defaultHostBudget();
}

void setGpuMemoryBudget(std::uint64_t bytes) { g_gpuBudget = bytes; }
void setGpuMemoryReported(std::uint64_t bytes) { g_gpuReported = bytes; }

std::string hostMemoryBudgetSource() {
    if (g_hostBudget.load()) return "--memory-budget";
    if (envSize("LUCENT_MEMORY_BUDGET")) return "LUCENT_MEMORY_BUDGET";
    return physicalMemoryBytes() ? "half of physical memory" : "default";
}

std::string gpuMemoryBudgetSource() {
    if (g_gpuBudget.load()) return "--gpu-memory-budget";
    if (envSize("LUCENT_GPU_MEMORY_BUDGET")) return "LUCENT_GPU_MEMORY_BUDGET";
    if (g_gpuReported.load()) return "dedicated memory reported by the GL driver";
    return physicalMemoryBytes() ? "half of physical memory" : "default";
}

std::uint64_t parseMemorySize(std::string_view raw, const std::string& what) {
    std::string s = trim(raw);
    auto bad = [&]() -> std::uint64_t {
        throw ValueError(what + ": '" + std::string(raw) +
                         "' is not a memory size (e.g. 512M, 2G, 1.5GiB, 65536)");
    };
    std::size_t n = 0;
    while (n < s.size() && (std::isdigit(static_cast<unsigned char>(s[n])) || s[n] == '.')) ++n;
    if (n == 0) return bad();
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + n, value);
    if (ec != std::errc() || ptr != s.data() + n) return bad();
    std::string unit = toLower(trim(std::string_view(s).substr(n)));
    if (unit.size() >= 2 && unit.compare(unit.size() - 2, 2, "ib") == 0) unit.resize(unit.size() - 2);
    else if (!unit.empty() && unit.back() == 'b') unit.pop_back();
    double scale = 1.0;
    if (unit.empty() || unit == "byte" || unit == "bytes") scale = 1.0;
    else if (unit == "k") scale = 1024.0;
    else if (unit == "m") scale = 1024.0 * 1024.0;
    else if (unit == "g") scale = 1024.0 * 1024.0 * 1024.0;
    else if (unit == "t") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
    else return bad();
    double bytes = std::floor(value * scale);
    // 2^64 is exactly representable; anything from there on does not fit.
    if (!(bytes >= 1.0) || !(bytes < 18446744073709551616.0))
        throw ValueError(what + ": '" + std::string(raw) + "' must be at least 1 byte and fit 64 bits");
    return static_cast<std::uint64_t>(bytes);
}

std::string formatMemorySize(std::uint64_t bytes) {
    const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
    double v = double(bytes);
    int u = -1;
    while (v >= 1024.0 && u < 5) {
        v /= 1024.0;
        ++u;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, v < 10.0 ? "%.2f %s" : v < 100.0 ? "%.1f %s" : "%.0f %s", v, units[u]);
    return buf;
}

std::int64_t hostBytesAllocated() { return g_hostBytes.load(std::memory_order_relaxed); }

void reserveHostBytes(std::uint64_t bytes, const std::string& what) {
    std::uint64_t budget = hostMemoryBudget();
    std::int64_t held = g_hostBytes.fetch_add(static_cast<std::int64_t>(bytes));
    std::uint64_t heldU = held > 0 ? std::uint64_t(held) : 0;
    if (bytes > budget || heldU > budget - bytes) {
        g_hostBytes.fetch_sub(static_cast<std::int64_t>(bytes));
        throw MemoryBudgetError(what + " needs " + std::to_string(bytes) + " bytes (" + formatMemorySize(bytes) +
                                "), more than the " + formatMemorySize(heldU < budget ? budget - heldU : 0) +
                                " left of the memory budget of " + formatMemorySize(budget) + " (" +
                                hostMemoryBudgetSource() + "; " + formatMemorySize(heldU) + " in use); " +
                                budgetHint("--memory-budget", "LUCENT_MEMORY_BUDGET"));
    }
}

void releaseHostBytes(std::uint64_t bytes) { g_hostBytes.fetch_sub(static_cast<std::int64_t>(bytes)); }

void checkGpuAllocation(std::uint64_t bytes, const std::string& what) {
    std::uint64_t budget = gpuMemoryBudget();
    std::int64_t held = gpuBytesAllocated();
    std::uint64_t heldU = held > 0 ? std::uint64_t(held) : 0;
    if (bytes > budget || heldU > budget - bytes)
        throw MemoryBudgetError(what + " needs " + std::to_string(bytes) + " bytes (" + formatMemorySize(bytes) +
                                ") of GPU memory, more than the " +
                                formatMemorySize(heldU < budget ? budget - heldU : 0) +
                                " left of the GPU memory budget of " + formatMemorySize(budget) + " (" +
                                gpuMemoryBudgetSource() + "; " + formatMemorySize(heldU) + " in use); " +
                                budgetHint("--gpu-memory-budget", "LUCENT_GPU_MEMORY_BUDGET"));
}

}  // namespace lucent
