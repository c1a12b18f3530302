#include "core/colorbleedingcluster.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <thread>
#include <unordered_map>

#include "core/colorbleedingdata.h"
#include "core/error.h"
#include "core/fileutil.h"
#include "core/reference/referencecache.h"
#include "core/reference/referencehash.h"
#include "core/reference/referencerenderer.h"
#include "core/scene.h"
#include "core/strutil.h"
#include "core/volume.h"

namespace lucent {

glm::ivec3 localHistogramGrid(glm::ivec3 dims, int resolution) {
    if (resolution <= 0) return glm::max(dims, glm::ivec3(1));
    int longest = std::max({dims.x, dims.y, dims.z, 1});
    glm::ivec3 g;
    for (int i = 0; i < 3; ++i)
        g[i] = std::max(1, int(std::lround(double(resolution) * double(dims[i]) / double(longest))));
    // Cells finer than voxels would repeat voxels' histograms at a higher memory cost.
    return glm::clamp(g, glm::ivec3(1), glm::max(dims, glm::ivec3(1)));
}

glm::ivec3 cellCentreVoxel(glm::ivec3 cell, glm::ivec3 grid, glm::ivec3 dims) {
    glm::ivec3 v;
    for (int i = 0; i < 3; ++i) {
        // Integer form of floor((c + 0.5) / grid * dims): exact, so CPU and GPU agree.
        long long num = (2LL * cell[i] + 1) * dims[i];
        v[i] = std::clamp(int(num / (2LL * grid[i])), 0, dims[i] - 1);
    }
    return v;
}

std::vector<NeighbourOffset> neighbourhood(float radius, glm::vec3 spacing) {
    const double dmin = std::max(1e-30, double(std::min({spacing.x, spacing.y, spacing.z})));
    const double r = std::isfinite(radius) ? std::max(0.0, double(radius)) : 0.0;
    std::vector<NeighbourOffset> out{{glm::ivec3(0), 1.0f}};
    glm::ivec3 reach;
    for (int a = 0; a < 3; ++a) reach[a] = int(std::floor(r * dmin / double(spacing[a])));
    for (int k = -reach.z; k <= reach.z; ++k)
        for (int j = -reach.y; j <= reach.y; ++j)
            for (int i = -reach.x; i <= reach.x; ++i) {
                if (i == 0 && j == 0 && k == 0) continue;
                glm::dvec3 d = glm::dvec3(i, j, k) * glm::dvec3(spacing);
                double u = std::sqrt(glm::dot(d, d)) / dmin;
                if (u > r) continue;
                double m = std::max(u, 1.0);
                out.push_back({{i, j, k}, float(1.0 / (m * m))});
            }
    return out;
}

int histogramBin(double s, int bins) {
    if (!std::isfinite(s)) s = 0.0;
    s = std::clamp(s, 0.0, 1.0);
    return std::min(int(s * bins), bins - 1);
}

CellHistograms::CellHistograms(const Volume& volume, const LocalHistogramParams& p)
    : dims(volume.dims()), grid(localHistogramGrid(volume.dims(), p.resolution)), bins(p.bins()),
      voxelBin(volume.voxelCount()), offsets(neighbourhood(p.radius, volume.spacing())) {
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                double v = volume.voxel(i, j, k);
                if (!std::isfinite(v)) v = 0.0;  // as the texture upload
                voxelBin[std::size_t(i) + std::size_t(dims.x) * (j + std::size_t(dims.y) * k)] =
                    std::uint8_t(histogramBin(volumeValueToTF(volume, v), bins));
            }
}

void CellHistograms::forSlabs(const std::function<void(int, int)>& slab, int threads,
                              const std::function<void(double)>& progress) const {
    const int n = threads > 0 ? threads : defaultReferenceThreads();
    const int batch = std::max(1, (grid.z + 15) / 16);
    for (int z = 0; z < grid.z; z += batch) {
        const int z1 = std::min(grid.z, z + batch);
        const int m = std::clamp(n, 1, z1 - z);
        std::vector<std::thread> pool;
        for (int t = 0; t < m; ++t) pool.emplace_back(slab, z + (z1 - z) * t / m, z + (z1 - z) * (t + 1) / m);
        for (auto& t : pool) t.join();
        if (progress) progress(double(z1) / grid.z);
    }
}

std::vector<std::uint16_t> localHistogramsCpu(const Volume& volume, const LocalHistogramParams& p,
                                              const std::function<void(double)>& progress, int threads) {
    const CellHistograms cells(volume, p);
    const glm::ivec3 g = cells.grid;
    const int bins = cells.bins;
    std::vector<std::uint16_t> out(std::size_t(g.x) * g.y * g.z * bins);
    cells.forSlabs(
        [&](int z0, int z1) {
            std::vector<float> h(static_cast<std::size_t>(bins));
            for (int k = z0; k < z1; ++k)
                for (int j = 0; j < g.y; ++j)
                    for (int i = 0; i < g.x; ++i) {
                        const float total = cells.accumulate(i, j, k, h.data());
                        std::uint16_t* dst = out.data() + cells.cellIndex(i, j, k) * bins;
                        for (int b = 0; b < bins; ++b)
                            dst[b] = std::uint16_t(std::lround(std::clamp(h[b] / total, 0.0f, 1.0f) * 65535.0f));
                    }
        },
        threads, progress);
    return out;
}

UniqueHistograms deduplicateHistograms(const std::uint16_t* q, std::size_t cells, int bins) {
    UniqueHistograms u;
    u.cellToUnique.resize(cells);
    std::unordered_map<std::uint64_t, std::uint32_t> index;
    index.reserve(cells / 4 + 16);
    const std::size_t rowBytes = std::size_t(bins) * sizeof(std::uint16_t);
    for (std::size_t c = 0; c < cells; ++c) {
        const std::uint16_t* h = q + c * bins;
        // Open addressing over seeds: a hash collision between different histograms moves on.
        for (std::uint64_t seed = 0;; ++seed) {
            std::uint64_t key = hashBytes(h, rowBytes, seed);
            auto [it, inserted] = index.try_emplace(key, std::uint32_t(u.counts.size()));
            if (inserted) {
                u.histograms.insert(u.histograms.end(), h, h + bins);
                u.counts.push_back(1.0);
                u.cellToUnique[c] = it->second;
                break;
            }
            if (std::memcmp(u.histograms.data() + std::size_t(it->second) * bins, h, rowBytes) == 0) {
                u.counts[it->second] += 1.0;
                u.cellToUnique[c] = it->second;
                break;
            }
        }
    }
    return u;
}

void assignNearestCpu(const float* points, std::size_t n, const float* centres, int k, int bins,
                      std::uint32_t* out) {
    auto work = [&](std::size_t begin, std::size_t end) {
        for (std::size_t p = begin; p < end; ++p) {
            const float* x = points + p * bins;
            float best = std::numeric_limits<float>::max();
            std::uint32_t bestIndex = 0;
            for (int c = 0; c < k; ++c) {
                const float* m = centres + std::size_t(c) * bins;
                float d = 0.0f;
                for (int b = 0; b < bins; ++b) d += (x[b] - m[b]) * (x[b] - m[b]);
                if (d < best) {
                    best = d;
                    bestIndex = std::uint32_t(c);
                }
            }
            out[p] = bestIndex;
        }
    };
    unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
    if (n < 4096 || threads == 1) {
        work(0, n);
        return;
    }
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back(work, n * t / threads, n * (t + 1) / threads);
    for (auto& t : pool) t.join();
}

namespace {

struct Node {
    std::vector<std::uint32_t> members;
    std::vector<double> mean;
    double sse = 0.0;
    bool splittable = true;
};

void nodeStatistics(Node& node, const float* points, const double* weights, int bins) {
    node.mean.assign(std::size_t(bins), 0.0);
    double w = 0.0;
    for (std::uint32_t m : node.members) {
        w += weights[m];
        for (int b = 0; b < bins; ++b) node.mean[b] += weights[m] * points[std::size_t(m) * bins + b];
    }
    for (double& v : node.mean) v = w > 0.0 ? v / w : 0.0;
    node.sse = 0.0;
    for (std::uint32_t m : node.members)
        for (int b = 0; b < bins; ++b) {
            double d = points[std::size_t(m) * bins + b] - node.mean[b];
            node.sse += weights[m] * d * d;
        }
    node.splittable = node.members.size() > 1 && node.sse > 0.0;
}

}  // namespace

KMeansResult kmeansHistograms(const float* points, const double* weights, std::size_t n, int bins,
                              int k, int iterations, const AssignNearest& assign,
                              const std::function<void(double)>& progress) {
    KMeansResult r;
    if (n == 0 || k <= 0 || bins <= 0) return r;
    // Seeding by variance bisection (as in median-cut color quantization, but cut at the
    // mean of the widest bin): deterministic and near the optimum already.
    std::vector<Node> nodes(1);
    nodes[0].members.resize(n);
    for (std::size_t i = 0; i < n; ++i) nodes[0].members[i] = std::uint32_t(i);
    nodeStatistics(nodes[0], points, weights, bins);
    while (int(nodes.size()) < k) {
        int pick = -1;
        for (int i = 0; i < int(nodes.size()); ++i)
            if (nodes[i].splittable && (pick < 0 || nodes[i].sse > nodes[pick].sse)) pick = i;
        if (pick < 0) break;
        Node& node = nodes[pick];
        int widest = 0;
        double widestVar = -1.0;
        for (int b = 0; b < bins; ++b) {
            double v = 0.0;
            for (std::uint32_t m : node.members) {
                double d = points[std::size_t(m) * bins + b] - node.mean[b];
                v += weights[m] * d * d;
            }
            if (v > widestVar) {
                widestVar = v;
                widest = b;
            }
        }
        Node low, high;
        for (std::uint32_t m : node.members)
            (points[std::size_t(m) * bins + widest] <= node.mean[widest] ? low : high).members.push_back(m);
        if (low.members.empty() || high.members.empty()) {
            node.splittable = false;
            continue;
        }
        nodeStatistics(low, points, weights, bins);
        nodeStatistics(high, points, weights, bins);
        nodes[pick] = std::move(low);
        nodes.push_back(std::move(high));
    }
    const int kk = int(nodes.size());
    r.centres.resize(std::size_t(kk) * bins);
    for (int c = 0; c < kk; ++c)
        for (int b = 0; b < bins; ++b) r.centres[std::size_t(c) * bins + b] = float(nodes[c].mean[b]);
    nodes.clear();

    // Lloyd's iterations: assignments (GPU or CPU) alternate with weighted means.
    std::vector<std::uint32_t> current(n, std::numeric_limits<std::uint32_t>::max()), next(n);
    std::vector<double> sums(std::size_t(kk) * bins);
    std::vector<double> mass(static_cast<std::size_t>(kk));
    for (int it = 0; it < iterations; ++it) {
        assign(points, n, r.centres.data(), kk, bins, next.data());
        std::size_t changes = 0;
        for (std::size_t i = 0; i < n; ++i) changes += next[i] != current[i];
        current.swap(next);
        r.iterations = it + 1;
        if (progress) progress(double(it + 1) / iterations);
        if (changes == 0) break;  // the centres below would not move
        std::fill(sums.begin(), sums.end(), 0.0);
        std::fill(mass.begin(), mass.end(), 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            std::uint32_t c = std::min<std::uint32_t>(current[i], std::uint32_t(kk - 1));
            mass[c] += weights[i];
            for (int b = 0; b < bins; ++b) sums[std::size_t(c) * bins + b] += weights[i] * points[i * bins + b];
        }
        for (int c = 0; c < kk; ++c)
            if (mass[c] > 0.0)  // an emptied cluster keeps its centre
                for (int b = 0; b < bins; ++b)
                    r.centres[std::size_t(c) * bins + b] = float(sums[std::size_t(c) * bins + b] / mass[c]);
    }
    if (iterations <= 0) assign(points, n, r.centres.data(), kk, bins, current.data());
    for (std::size_t i = 0; i < n; ++i) {
        const float* m = r.centres.data() + std::size_t(std::min<std::uint32_t>(current[i], kk - 1)) * bins;
        for (int b = 0; b < bins; ++b) {
            double d = double(points[i * bins + b]) - m[b];
            r.sse += weights[i] * d * d;
        }
    }
    return r;
}

// ---------------------------------------------------------------------------------------
// Disk cache

namespace {

constexpr char kMagic[8] = {'L', 'U', 'C', 'L', 'H', 'C', '\0', '\0'};
constexpr std::uint32_t kFormatVersion = 1;

template <class T> void append(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T> bool take(const std::string& in, std::size_t& offset, T& v) {
    if (offset + sizeof v > in.size()) return false;
    std::memcpy(&v, in.data() + offset, sizeof v);
    offset += sizeof v;
    return true;
}

}  // namespace

std::filesystem::path localHistogramCacheDirectory() { return cacheDirectory("colorbleeding"); }

std::string localHistogramCacheKey(const Volume& v, const LocalHistogramParams& p) {
    std::string k;
    auto line = [&](const char* name, const std::string& value) { appendKeyLine(k, name, value); };
    line("model", std::to_string(kLocalHistogramModelVersion));
    k += volumeKeyLines(v);
    line("radius", formatFloat(p.radius));
    line("bins", std::to_string(p.bins()));
    line("clusters", std::to_string(p.clusters));
    line("resolution", std::to_string(p.resolution));
    line("iterations", std::to_string(p.iterations));
    return k;
}

std::filesystem::path localHistogramCacheFile(const std::filesystem::path& dir, const std::string& key) {
    return dir / (hashToHex(hashString(key)) + ".llhc");
}

bool readLocalHistogramCache(const std::filesystem::path& file, const std::string& key,
                             LocalHistogramData& data) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return false;
    std::size_t o = sizeof kMagic;
    std::uint32_t format = 0, keyLength = 0;
    if (!take(bytes, o, format) || !take(bytes, o, keyLength) || format != kFormatVersion ||
        keyLength != key.size() || o + keyLength > bytes.size() || bytes.compare(o, keyLength, key) != 0)
        return false;
    o += keyLength;
    std::int32_t g[3], bins = 0, clusters = 0;
    std::uint64_t unique = 0;
    for (auto& v : g)
        if (!take(bytes, o, v) || v < 1 || v > 65536) return false;
    if (!take(bytes, o, bins) || !take(bytes, o, clusters) || !take(bytes, o, unique)) return false;
    if (bins < 2 || bins > 64 || clusters < 1 || clusters > 65536) return false;
    std::size_t cells = std::size_t(g[0]) * g[1] * g[2];
    std::size_t need = cells * sizeof(std::uint16_t) + std::size_t(clusters) * bins * sizeof(float);
    if (bytes.size() - o != need) return false;
    std::vector<std::uint16_t> ids(cells);
    std::memcpy(ids.data(), bytes.data() + o, cells * sizeof(std::uint16_t));
    o += cells * sizeof(std::uint16_t);
    std::vector<float> reps(std::size_t(clusters) * bins);
    std::memcpy(reps.data(), bytes.data() + o, reps.size() * sizeof(float));
    for (std::uint16_t id : ids)
        if (id >= clusters) return false;
    for (float v : reps)
        if (!std::isfinite(v)) return false;
    data.grid = {g[0], g[1], g[2]};
    data.bins = bins;
    data.clusters = clusters;
    data.uniqueHistograms = std::size_t(unique);
    data.cellClusters = std::move(ids);
    data.representatives = std::move(reps);
    return true;
}

void writeLocalHistogramCache(const std::filesystem::path& file, const std::string& key,
                              const LocalHistogramData& data) {
    std::string out(kMagic, sizeof kMagic);
    append(out, kFormatVersion);
    append(out, std::uint32_t(key.size()));
    out += key;
    for (int a = 0; a < 3; ++a) append(out, std::int32_t(data.grid[a]));
    append(out, std::int32_t(data.bins));
    append(out, std::int32_t(data.clusters));
    append(out, std::uint64_t(data.uniqueHistograms));
    out.append(reinterpret_cast<const char*>(data.cellClusters.data()),
               data.cellClusters.size() * sizeof(std::uint16_t));
    out.append(reinterpret_cast<const char*>(data.representatives.data()),
               data.representatives.size() * sizeof(float));
    writeFileAtomic(file, out);
}

}  // namespace lucent
