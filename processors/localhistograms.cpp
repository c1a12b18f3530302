#include "processors/localhistograms.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/gl/glbuffer.h"
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/scene.h"

namespace lucent {

LocalHistograms::LocalHistograms()
    : radius("radius", "Radius", "Neighbourhood radius r in voxel lengths (smallest spacing)", 2.0f,
             0.0f, 32.0f),
      binsLog2("binsLog2", "Bins (b)", "2^b histogram bins over the transfer-function coordinate", 4,
               1, 6),
      clusters("clusters", "Clusters", "Most clusters n_c of local histograms", 2048, 1, 4096),
      resolution("resolution", "Resolution", "Cells along the longest axis (0: one per voxel)", 0, 0,
                 1024),
      iterations("iterations", "k-means iterations", "Lloyd iterations at most", 8, 0, 100),
      cache("cache", "Disk cache", "Load and store the result on disk", true),
      device("device", "Device", "Where the histogram pass and the k-means assignments run",
             {{"auto", "GPU, CPU on a software rasterizer"}, {"gpu", "GPU compute shaders"},
              {"cpu", "CPU threads"}},
             "auto") {
    addPort(volume);
    addPort(histograms);
    for (Property* p : std::initializer_list<Property*>{&radius, &binsLog2, &clusters, &resolution,
                                                        &iterations, &cache, &device})
        addProperty(*p);
    radius.setQualityKnob();
    clusters.setQualityKnob();
    resolution.setQualityKnob();
}

LocalHistogramParams LocalHistograms::params() const {
    LocalHistogramParams p;
    p.radius = radius.get();
    p.binsLog2 = binsLog2.get();
    p.clusters = clusters.get();
    p.resolution = resolution.get();
    p.iterations = iterations.get();
    return p;
}

namespace {

/// The k-means assignment step on the GPU (shaders/localhistograms_assign.comp). The points
/// stay the same across Lloyd iterations (AssignNearest): they are uploaded once, only the
/// centres each time.
AssignNearest gpuAssign(ShaderManager& shaders, int bins) {
    struct Uploaded {
        const float* points = nullptr;
        std::size_t n = 0;
        Buffer buffer{GL_SHADER_STORAGE_BUFFER};
    };
    auto uploaded = std::make_shared<Uploaded>();
    return [&shaders, bins, uploaded](const float* points, std::size_t n, const float* centres, int k,
                                      int b, std::uint32_t* out) {
        if (b != bins) throw Error("localhistograms: internal error, bin count changed");
        if (n == 0) return;
        auto program = shaders.program(
            {"", "", "localhistograms_assign.comp", {{"HISTOGRAM_BINS", std::to_string(bins)}}});
        if (uploaded->points != points || uploaded->n != n) {
            uploaded->buffer.setData(n * bins * sizeof(float), points);
            uploaded->points = points;
            uploaded->n = n;
        }
        Buffer centreBuffer(GL_SHADER_STORAGE_BUFFER), outBuffer(GL_SHADER_STORAGE_BUFFER);
        centreBuffer.setData(std::size_t(k) * bins * sizeof(float), centres);
        outBuffer.setData(n * sizeof(std::uint32_t), nullptr, GL_DYNAMIC_READ);
        uploaded->buffer.bindBase(0);
        centreBuffer.bindBase(1);
        outBuffer.bindBase(2);
        program->setUniform("pointCount", unsigned(n));
        program->setUniform("centreCount", k);
        std::size_t groups = (n + 63) / 64;
        GLuint gx = GLuint(std::min<std::size_t>(groups, 65535));
        GLuint gy = GLuint((groups + gx - 1) / gx);
        program->dispatch(gx, gy, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glGetNamedBufferSubData(outBuffer.id(), 0, GLsizeiptr(n * sizeof(std::uint32_t)), out);
        for (GLuint i = 0; i < 3; ++i) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, i, 0);
    };
}

/// Pass 1 on the GPU (shaders/localhistograms.comp): the quantized local histogram of every
/// cell, dispatched in slabs for the progress.
std::vector<std::uint16_t> histogramsOnGpu(ProcessContext& ctx, const Volume& vol,
                                           const LocalHistogramParams& p, glm::ivec3 grid) {
    const int bins = p.bins();
    const std::size_t cells = std::size_t(grid.x) * grid.y * grid.z;
    std::vector<NeighbourOffset> offsets = neighbourhood(p.radius, vol.spacing());
    std::vector<glm::vec4> offsetData;
    offsetData.reserve(offsets.size());
    for (const auto& o : offsets) offsetData.emplace_back(glm::vec3(o.offset), o.weight);
    Buffer offsetBuffer(GL_SHADER_STORAGE_BUFFER), histogramBuffer(GL_SHADER_STORAGE_BUFFER);
    offsetBuffer.setData(offsetData.size() * sizeof(glm::vec4), offsetData.data());
    histogramBuffer.setData(cells * bins * sizeof(std::uint16_t), nullptr, GL_DYNAMIC_READ);
    auto program = ctx.shaders->program(
        {"", "", "localhistograms.comp", {{"HISTOGRAM_BINS", std::to_string(bins)}}});
    program->setUniform("volumeToTF", volumeTextureToTF(vol));
    program->setUniform("volumeDims", vol.dims());
    program->setUniform("gridDims", grid);
    program->setUniform("offsetCount", int(offsets.size()));
    vol.texture().bind(2);
    offsetBuffer.bindBase(0);
    histogramBuffer.bindBase(1);
    // About 16 slabs; each a whole number of 4-cell work groups.
    const int slab = std::max(4, (grid.z / 16 + 3) / 4 * 4);
    for (int z = 0; z < grid.z; z += slab) {
        program->setUniform("zOffset", z);
        program->dispatch(GLuint(grid.x + 3) / 4, GLuint(grid.y + 3) / 4,
                          GLuint(std::min(slab, grid.z - z) + 3) / 4);
        glFinish();
        ctx.reportProgress(0.5 * double(std::min(z + slab, grid.z)) / grid.z);
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<std::uint16_t> quantized(cells * bins);
    glGetNamedBufferSubData(histogramBuffer.id(), 0, GLsizeiptr(quantized.size() * sizeof(std::uint16_t)),
                            quantized.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, 0);
    return quantized;
}

}  // namespace

void LocalHistograms::compute(ProcessContext& ctx, const Volume& vol, const LocalHistogramParams& p,
                              LocalHistogramData& out) const {
    const int bins = p.bins();
    const glm::ivec3 grid = localHistogramGrid(vol.dims(), p.resolution);
    const std::size_t cells = std::size_t(grid.x) * grid.y * grid.z;
    out.grid = grid;
    out.bins = bins;
    // The compute shaders where a GPU runs them; on a software rasterizer (llvmpipe) the CPU
    // loops are several times faster (docs/colorbleeding.md).
    const bool software = !ctx.gl || ctx.gl->isSoftware();
    const bool onGpu = device.get() == "gpu" || (device.get() == "auto" && !software);
    ctx.stats["gpu"] = onGpu ? 1 : 0;

    const auto passStart = std::chrono::steady_clock::now();
    std::vector<std::uint16_t> quantized;
    if (onGpu) {
        quantized = histogramsOnGpu(ctx, vol, p, grid);
    } else {
        quantized = localHistogramsCpu(vol, p, [&](double f) { ctx.reportProgress(0.5 * f); });
    }
    const auto histogramsDone = std::chrono::steady_clock::now();
    ctx.stats["histogramMs"] =
        std::chrono::duration<double, std::milli>(histogramsDone - passStart).count();

    // Equal histograms (empty space, homogeneous material) are clustered once, weighted.
    UniqueHistograms unique = deduplicateHistograms(quantized.data(), cells, bins);
    quantized = std::vector<std::uint16_t>();
    out.uniqueHistograms = unique.size();
    std::vector<float> points(unique.histograms.size());
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = unique.histograms[i] / 65535.0f;
    ctx.reportProgress(0.55);

    std::vector<std::uint32_t> uniqueCluster(unique.size());
    int centreCount = 0;
    AssignNearest assign = onGpu ? gpuAssign(*ctx.shaders, bins) : AssignNearest(assignNearestCpu);
    if (unique.size() <= std::size_t(p.clusters)) {
        // No more distinct histograms than clusters: every one is its own, exactly.
        for (std::size_t i = 0; i < unique.size(); ++i) uniqueCluster[i] = std::uint32_t(i);
        centreCount = int(unique.size());
        ctx.stats["kmeansIterations"] = 0;
    } else {
        // k-means on at most max(32768, 16 n_c) histograms: all distinct ones, or a
        // systematic sample of the cells (each pick weighs one cell), then one assignment
        // of every distinct histogram to the final centres.
        const std::size_t limit = std::max<std::size_t>(32768, 16 * std::size_t(p.clusters));
        std::vector<float> sample;
        std::vector<double> weights;
        const float* kPoints = points.data();
        const double* kWeights = unique.counts.data();
        std::size_t kCount = unique.size();
        if (unique.size() > limit) {
            std::vector<std::int64_t> slot(unique.size(), -1);
            for (std::size_t i = 0; i < limit; ++i) {
                std::size_t cell = std::size_t((2 * double(i) + 1) * double(cells) / (2 * double(limit)));
                std::uint32_t u = unique.cellToUnique[std::min(cell, cells - 1)];
                if (slot[u] < 0) {
                    slot[u] = std::int64_t(weights.size());
                    weights.push_back(0.0);
                    sample.insert(sample.end(), points.begin() + std::ptrdiff_t(u) * bins,
                                  points.begin() + std::ptrdiff_t(u + 1) * bins);
                }
                weights[std::size_t(slot[u])] += 1.0;
            }
            kPoints = sample.data();
            kWeights = weights.data();
            kCount = weights.size();
        }
        KMeansResult km = kmeansHistograms(kPoints, kWeights, kCount, bins, p.clusters, p.iterations,
                                           assign, [&](double f) { ctx.reportProgress(0.55 + 0.35 * f); });
        centreCount = int(km.centres.size() / bins);
        assign(points.data(), unique.size(), km.centres.data(), centreCount, bins, uniqueCluster.data());
        ctx.stats["kmeansIterations"] = km.iterations;
    }

    // Representatives: the weighted mean of each cluster's members, renormalized to sum 1
    // (16-bit rounding); empty clusters are dropped and the ids compacted.
    std::vector<double> sums(std::size_t(centreCount) * bins, 0.0), mass(std::size_t(centreCount), 0.0);
    for (std::size_t i = 0; i < unique.size(); ++i) {
        std::uint32_t c = uniqueCluster[i];
        mass[c] += unique.counts[i];
        for (int b = 0; b < bins; ++b) sums[std::size_t(c) * bins + b] += unique.counts[i] * points[i * bins + b];
    }
    std::vector<std::uint16_t> compact(std::size_t(centreCount), 0);
    out.representatives.clear();
    int used = 0;
    for (int c = 0; c < centreCount; ++c) {
        if (mass[c] <= 0.0) continue;
        double total = 0.0;
        for (int b = 0; b < bins; ++b) total += sums[std::size_t(c) * bins + b];
        for (int b = 0; b < bins; ++b)
            out.representatives.push_back(total > 0.0 ? float(sums[std::size_t(c) * bins + b] / total)
                                                      : (b == 0 ? 1.0f : 0.0f));
        compact[c] = std::uint16_t(used++);
    }
    out.clusters = used;
    out.cellClusters.resize(cells);
    for (std::size_t c = 0; c < cells; ++c) out.cellClusters[c] = compact[uniqueCluster[unique.cellToUnique[c]]];
    // Peak temporaries: the quantized histograms (16 bits per bin; on the GPU path also the
    // GPU buffer), the distinct histograms as floats, the cell-to-histogram map.
    ctx.stats["workingBytes"] = double((onGpu ? 2 : 1) * cells * bins * sizeof(std::uint16_t) +
                                       unique.size() * bins * (sizeof(float) + sizeof(std::uint16_t)) +
                                       cells * sizeof(std::uint32_t));
    ctx.stats["clusterMs"] = std::chrono::duration<double, std::milli>(
                                 std::chrono::steady_clock::now() - histogramsDone).count();
    ctx.reportProgress(1.0);
}

void LocalHistograms::process(ProcessContext& ctx) {
    auto vol = volume.data();
    const LocalHistogramParams p = params();
    const auto start = std::chrono::steady_clock::now();
    auto out = std::make_shared<LocalHistogramData>();
    out->volumeDims = vol->dims();
    out->radius = p.radius;

    bool hit = false;
    std::filesystem::path file;
    std::string key;
    const std::filesystem::path dir = cache.get() ? localHistogramCacheDirectory() : std::filesystem::path();
    if (!dir.empty()) {
        key = localHistogramCacheKey(*vol, p);
        file = localHistogramCacheFile(dir, key);
        hit = readLocalHistogramCache(file, key, *out) &&
              out->grid == localHistogramGrid(vol->dims(), p.resolution) && out->bins == p.bins();
        if (hit) ctx.reportProgress(1.0);
    }
    if (!hit) {
        compute(ctx, *vol, p, *out);
        if (!dir.empty()) {
            try {
                std::error_code ec;
                std::filesystem::create_directories(dir, ec);
                if (ec) throw Error(dir.string() + ": cannot create the cache folder: " + ec.message());
                writeLocalHistogramCache(file, key, *out);
                ctx.stats["cacheWritten"] = 1;
            } catch (const std::exception&) {
                ctx.stats["cacheWritten"] = 0;  // the result is still valid, only not stored
            }
        }
    }

    out->clusterIds = std::make_shared<Texture3D>(out->grid, GL_R16UI, GL_RED_INTEGER,
                                                  GL_UNSIGNED_SHORT, out->cellClusters.data());
    out->clusterIds->setFilter(GL_NEAREST, GL_NEAREST);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ctx.stats["cacheHit"] = hit ? 1 : 0;
    ctx.stats["preprocessMs"] = ms;
    ctx.stats["bytes"] = double(out->cellClusters.size() * sizeof(std::uint16_t) +
                                out->representatives.size() * sizeof(float) + out->clusterIds->byteSize());
    ctx.stats["cells"] = double(out->cellCount());
    ctx.stats["uniqueHistograms"] = double(out->uniqueHistograms);
    ctx.stats["clusters"] = out->clusters;
    histograms.setData(std::move(out));
}

}  // namespace lucent
