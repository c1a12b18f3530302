#pragma once
// The CPU side of the local-histogram preprocessing (docs/colorbleeding.md): the
// neighbourhood, the binning, the deduplication and k-means clustering of histograms, and
// the on-disk cache. The GPU computes the histograms and the nearest-centre assignments
// (processors/localhistograms.cpp); everything here is deterministic.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

class Volume;
struct LocalHistogramData;

/// Part of every cache key: bump it when the same inputs give different clusters.
inline constexpr std::uint32_t kLocalHistogramModelVersion = 1;

/// Parameters of the preprocessing.
struct LocalHistogramParams {
    float radius = 2.0f;   // in units of the smallest voxel spacing d_min
    int binsLog2 = 4;      // b: 2^b bins
    int clusters = 256;    // n_c
    int resolution = 0;    // cells along the longest axis; 0: one cell per voxel
    int iterations = 8;    // k-means iterations at most
    int bins() const { return 1 << binsLog2; }
};

/// The cell grid: the volume's own dims for resolution 0, else `resolution` cells along the
/// longest axis and the other axes in proportion (at least 1, at most the volume's own).
glm::ivec3 localHistogramGrid(glm::ivec3 volumeDims, int resolution);
/// The voxel a cell reads as its centre x: the one containing the cell's centre.
glm::ivec3 cellCentreVoxel(glm::ivec3 cell, glm::ivec3 grid, glm::ivec3 volumeDims);

/// One neighbour x~ = x + offset (voxels) with weight f_dist(|x - x~| / d_min), where
/// f_dist(u) = 1 / max(u, 1)^2: every distance shell inside r contributes equally, the solid
/// angle it covers seen from x (the inverse-square falloff of light). All integer offsets
/// with |offset * spacing| <= r d_min, and always offset 0 (weight 1), so r < 1 voxel gives
/// the voxel's own bin.
struct NeighbourOffset {
    glm::ivec3 offset;
    float weight;
};
std::vector<NeighbourOffset> neighbourhood(float radius, glm::vec3 spacing);

/// Bin of a transfer-function coordinate s: floor(clamp(s, 0, 1) * bins), at most bins - 1;
/// a non-finite s counts as 0 (the texture upload replaces NaN voxels by 0 as well).
int histogramBin(double s, int bins);

/// What both CPU histogram passes share (localHistogramsCpu in float, like the shader; the
/// reference's referenceLocalHistograms in double): each voxel's bin once, the neighbourhood,
/// and the weighted histogram of one cell.
struct CellHistograms {
    CellHistograms(const Volume& volume, const LocalHistogramParams& params);
    glm::ivec3 dims;   // the volume's
    glm::ivec3 grid;   // localHistogramGrid
    int bins;
    std::vector<std::uint8_t> voxelBin;     // histogramBin of every voxel (x fastest)
    std::vector<NeighbourOffset> offsets;   // neighbourhood(radius, spacing)

    std::size_t cellIndex(int i, int j, int k) const {
        return std::size_t(i) + std::size_t(grid.x) * (std::size_t(j) + std::size_t(grid.y) * std::size_t(k));
    }
    /// Writes cell (i, j, k)'s weighted bin counts into h[0 .. bins) and returns their total
    /// weight, at least 1: the centre voxel is always inside.
    template <class Real> Real accumulate(int i, int j, int k, Real* h) const {
        const glm::ivec3 x = cellCentreVoxel({i, j, k}, grid, dims);
        std::fill(h, h + bins, Real(0));
        Real total = 0;
        for (const auto& o : offsets) {
            const glm::ivec3 y = x + o.offset;
            if (y.x < 0 || y.y < 0 || y.z < 0 || y.x >= dims.x || y.y >= dims.y || y.z >= dims.z) continue;
            h[voxelBin[std::size_t(y.x) + std::size_t(dims.x) * (std::size_t(y.y) + std::size_t(dims.y) * std::size_t(y.z))]] +=
                Real(o.weight);
            total += Real(o.weight);
        }
        return total;
    }
    /// Runs slab(z0, z1) over the cell slices on `threads` threads (0: all cores), in about 16
    /// batches; `progress` hears the finished fraction after each, from the calling thread.
    void forSlabs(const std::function<void(int, int)>& slab, int threads,
                  const std::function<void(double)>& progress = {}) const;
};

/// The CPU path of the histogram pass (shaders/localhistograms.comp computes the same on the
/// GPU): per cell, bins values round(LH_j * 65535), accumulated in float like the shader.
/// Faster than the compute shader on llvmpipe (docs/colorbleeding.md). `progress` hears the
/// finished fraction from the calling thread; `threads` 0: all cores.
std::vector<std::uint16_t> localHistogramsCpu(const Volume& volume, const LocalHistogramParams& params,
                                              const std::function<void(double)>& progress = {},
                                              int threads = 0);

/// Distinct quantized histograms (bins uint16 each) with their multiplicities.
struct UniqueHistograms {
    std::vector<std::uint16_t> histograms;  // unique x bins
    std::vector<double> counts;             // cells per unique histogram
    std::vector<std::uint32_t> cellToUnique;
    std::size_t size() const { return counts.size(); }
};
UniqueHistograms deduplicateHistograms(const std::uint16_t* quantized, std::size_t cells, int bins);

/// For each of n points (bins floats) the index of the nearest of k centres (squared
/// Euclidean distance, ties to the lower index). kmeansHistograms passes the same points,
/// unchanged, on every call, so an implementation may keep them (the GPU one uploads them
/// once).
using AssignNearest = std::function<void(const float* points, std::size_t n, const float* centres,
                                         int k, int bins, std::uint32_t* out)>;
void assignNearestCpu(const float* points, std::size_t n, const float* centres, int k, int bins,
                      std::uint32_t* out);

struct KMeansResult {
    std::vector<float> centres;  // k' x bins, k' <= k (fewer when fewer distinct points)
    int iterations = 0;          // Lloyd iterations run
    double sse = 0.0;            // weighted sum of squared distances at the end
};
/// Weighted k-means (Lloyd). Seeding by variance bisection (deterministic, O(n bins log k)):
/// the cluster with the largest weighted SSE is split at the weighted mean of its
/// highest-variance bin, until there are k clusters or none can be split. Then at most
/// `iterations` Lloyd steps, stopping when no point changes its cluster; an emptied cluster
/// keeps its centre. `progress` hears the fraction of iterations done.
KMeansResult kmeansHistograms(const float* points, const double* weights, std::size_t n, int bins,
                              int k, int iterations, const AssignNearest& assign,
                              const std::function<void(double)>& progress = {});

/// $LUCENT_CACHE_DIR/colorbleeding, else $XDG_CACHE_HOME/lucent/colorbleeding, else
/// $HOME/.cache/lucent/colorbleeding; empty when none is set.
std::filesystem::path localHistogramCacheDirectory();
/// Everything the clusters depend on, one "name=value" per line: model version, volume
/// dims, type, spacing, data range, voxel hash; radius, bins, clusters, resolution,
/// iterations.
std::string localHistogramCacheKey(const Volume& volume, const LocalHistogramParams& params);
std::filesystem::path localHistogramCacheFile(const std::filesystem::path& dir, const std::string& key);
/// File format (host byte order): "LUCLHC\0\0", uint32 format version, uint32 key length,
/// the key, int32 grid x y z, bins, clusters, uint64 unique histograms, then cells uint16
/// cluster ids and clusters x bins float32. False (data untouched) for a missing, truncated
/// or corrupt file, another key, an id out of range or a non-finite value.
bool readLocalHistogramCache(const std::filesystem::path& file, const std::string& key,
                             LocalHistogramData& data);
/// Writes atomically; throws Error when the folder cannot be written.
void writeLocalHistogramCache(const std::filesystem::path& file, const std::string& key,
                              const LocalHistogramData& data);

}  // namespace lucent
