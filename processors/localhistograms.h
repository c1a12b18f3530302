#pragma once
#include "core/colorbleedingcluster.h"
#include "core/colorbleedingdata.h"
#include "core/datatypes.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

/// The transfer-function independent preprocessing of color bleeding (docs/colorbleeding.md,
/// Ropinski et al. 2008): the normalized local histogram of every cell over a sphere of
/// radius r (GPU compute shader), deduplicated, clustered into at most n_c clusters by
/// weighted k-means (variance-bisection seeding, GPU assignment steps), and stored as a
/// cluster id per cell plus one representative histogram per cluster. It runs once per
/// volume and parameters: a transfer-function change re-runs only ColorBleeding. The result
/// is cached on disk (localHistogramCacheDirectory()), keyed by the voxels and parameters,
/// so the next run of the same network loads it.
/// Inport   volume.
/// Outport  histograms.
/// Properties:
///   radius      r, in voxel lengths of the smallest spacing (0..32, default 2); cost grows
///               with r^3 (the neighbours per cell). r < 1 sees only the voxel itself.
///   binsLog2    b: 2^b histogram bins over the transfer-function coordinate (1..6, default
///               4). More bins follow narrower TF features; memory and time grow with 2^b.
///   clusters    n_c, the most clusters (1..4096, default 2048, the paper's). Fewer distinct
///               histograms than n_c: each is its own cluster and the result is exact.
///   resolution  cells along the volume's longest axis (0..1024; 0, the default: one cell
///               per voxel; never finer than the voxels). A coarser grid divides the
///               preprocessing time by the cell ratio; use ColorBleeding's trilinear filter.
///   iterations  k-means (Lloyd) iterations at most (0..100, default 8); stops earlier when
///               no histogram changes its cluster.
///   cache       read and write the disk cache (default true).
///   device      auto (default: GPU compute shaders, CPU threads on a software rasterizer
///               such as llvmpipe, where they are faster) | gpu | cpu: where the histogram
///               pass and the k-means assignments run. Both compute the same model; the
///               cache does not tell them apart.
/// Stats: cacheHit (0/1), preprocessMs (all of process()), bytes (host + GPU bytes of the
/// result), cells, uniqueHistograms, clusters; when computed: histogramMs (GPU pass),
/// clusterMs (deduplication, k-means, assignment), kmeansIterations, workingBytes (peak
/// temporaries), cacheWritten (0/1, with the cache on), gpu (1: ran on the GPU).
class LocalHistograms : public Processor {
    LUCENT_PROCESSOR(LocalHistograms, "LocalHistograms", "Volume Processing",
                     "Clustered local histograms per voxel (color bleeding preprocessing)")
public:
    LocalHistograms();
    void process(ProcessContext& ctx) override;
    bool usesImageSize() const override { return false; }
    LocalHistogramParams params() const;

    Inport<Volume> volume{"volume", "the volume"};
    Outport<LocalHistogramData> histograms{"histograms", "cluster id per cell, histogram per cluster"};

    FloatProperty radius;
    IntProperty binsLog2;
    IntProperty clusters;
    IntProperty resolution;
    IntProperty iterations;
    BoolProperty cache;
    OptionProperty device;

private:
    void compute(ProcessContext& ctx, const Volume& vol, const LocalHistogramParams& p,
                 LocalHistogramData& out) const;
};

}  // namespace lucent
