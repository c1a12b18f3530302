#pragma once
// Port data of color bleeding and local ambient occlusion (docs/colorbleeding.md), after
// Ropinski et al., "Interactive Volume Rendering with Dynamic Ambient Occlusion and Color
// Bleeding" (Eurographics 2008).
//   LocalHistograms (per volume, TF independent): per cell a cluster id, per cluster the
//   representative local histogram LH over 2^b bins of the transfer-function coordinate.
//   ColorBleeding (per TF change, cheap): per cluster the environment color E_env and the
//   local occlusion O_env, read by the Raycaster with shading = colorBleeding.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "core/gl/gltexture.h"
#include "core/port.h"

namespace lucent {

class Program;
class TransferFunction;

/// Clustered local histograms of one volume. Cell c of the grid covers the voxels around its
/// centre (c + 0.5) / grid in texture space; with the volume's own resolution cell = voxel.
struct LocalHistogramData {
    glm::ivec3 grid{0};        // cells per axis
    glm::ivec3 volumeDims{0};  // the volume it was computed for
    int bins = 0;              // 2^b
    float radius = 0.0f;       // neighbourhood radius in units of the smallest voxel spacing
    int clusters = 0;          // representative histograms (non-empty clusters)
    /// Per cell (index i + grid.x * (j + grid.y * k)) its cluster in [0, clusters).
    std::vector<std::uint16_t> cellClusters;
    /// clusters x bins: the mean of the member histograms; each row sums to 1.
    std::vector<float> representatives;
    /// Distinct (16-bit quantized) histograms the clustering saw.
    std::size_t uniqueHistograms = 0;
    /// cellClusters as an R16UI 3D texture (nearest), for the Raycaster's first lookup.
    std::shared_ptr<Texture3D> clusterIds;

    std::size_t cellCount() const { return std::size_t(grid.x) * grid.y * grid.z; }
    const float* histogram(int cluster) const { return representatives.data() + std::size_t(cluster) * bins; }
};

/// Per bin j of [j/B, (j+1)/B) the transfer function averaged over the bin (16 midpoint
/// samples): alpha[j] = mean tau_alpha, colorAlpha[j] = mean tau_alpha * tau_rgb. Averaging,
/// not the bin centre, keeps a narrow TF peak inside a bin visible.
struct BinnedTransferFunction {
    std::vector<double> alpha;
    std::vector<glm::dvec3> colorAlpha;
};
BinnedTransferFunction binTransferFunction(const TransferFunction& tf, int bins);

/// E_env = sum_j tau_alpha(j) tau_rgb(j) LH_j and O_env = sum_j tau_alpha(j) LH_j for a
/// normalized histogram (sum LH_j = 1), so E_env is in [0,1]^3 and O_env in [0,1]; the
/// paper's 1 / (2/3 pi r^3) is the normalization LH already carries. A TF with zero alpha
/// everywhere gives exactly (0, 0).
glm::dvec4 environmentOf(const BinnedTransferFunction& tf, const double* histogram, int bins);
glm::dvec4 environmentOf(const BinnedTransferFunction& tf, const float* histogram, int bins);
/// environmentOf every cluster's representative histogram, for transfer function tf.
std::vector<glm::dvec4> clusterEnvironments(const LocalHistogramData& histograms,
                                            const TransferFunction& tf);

/// Per cluster E_env and O_env for the current transfer function.
struct ColorBleedingData {
    std::shared_ptr<const LocalHistogramData> histograms;
    /// RGBA32F, nearest: cluster id = x + width * y; rgb = E_env, a = O_env.
    std::shared_ptr<Texture2D> environment;
    int width = 0;
    /// The same values on the host, one per cluster.
    std::vector<glm::vec4> perCluster;
    /// Weight of the environment's chroma: chroma = mix(tau, E_env / O_env, min(strength O_env, 1)).
    float strength = 1.0f;
    /// The Raycaster's lookup: the sample's cell (false, the paper's two lookups) or the
    /// trilinear blend of the eight cells around it (true: 16 lookups, no cell blocks).
    bool trilinear = false;
};

/// Binds the cluster ids to unit 6 and the environment to unit 7 and sets the uniforms that
/// lib/colorbleeding.glsl reads. Called by the Raycaster after it bound its own textures.
void bindColorBleeding(Program& program, const ColorBleedingData& data);

template <> struct PortTraits<LocalHistogramData> {
    static constexpr const char* name = "LocalHistograms";
    static constexpr const char* color = "#bb7744";
};
template <> struct PortTraits<ColorBleedingData> {
    static constexpr const char* name = "ColorBleeding";
    static constexpr const char* color = "#aa5522";
};

}  // namespace lucent
