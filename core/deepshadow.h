#pragma once
// Deep shadow maps (docs/deepshadowmaps.md): the CPU mirror of the DeepShadowMapper's
// sampling and compression (shaders/deepshadowmapper.comp) and of the Raycaster's lookup
// (deepShadowTexel in shaders/lib/shadows.glsl). Pure C++, no GL: the unit tests check the
// compression against closed forms and the end-to-end tests compare the GPU's maps with it.
// Keep the three in step.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace lucent {

/// DeepShadowMap::kUnused (core/shadowdata.h): the depth of a layer that holds no point.
constexpr float kDeepShadowUnused = 3.0e38f;
/// The most steps one light ray takes (as MAX_SHADOW_SAMPLES of lib/shadowrays.glsl).
constexpr int kDeepShadowMaxSteps = 1 << 16;

/// A sample or control point of a transmittance function: depth along the light ray
/// (LightFrame depth, world units) and the transmittance T from the light to that depth.
struct DeepShadowPoint {
    double depth = 0.0;
    double T = 1.0;
    bool operator==(const DeepShadowPoint&) const = default;
};

/// The sampled transmittance of one light ray, as the DeepShadowMapper takes it: the ray
/// crosses the volume between depths s0 < s1, `voxelsPerDepth` voxel lengths per unit of
/// depth (|d * dims| for the texture-space direction d). n = clamp(ceil(L rate), 1, 2^16)
/// steps of h = (s1 - s0) / n, L = (s1 - s0) voxelsPerDepth; step i takes its opacity at the
/// midpoint, a_i = alpha(s0 + (i + 0.5) h), and T_{i+1} = T_i (1 - a_i)^dt with
/// dt = L / n (T unchanged where a_i <= 0). Returns the n + 1 points (s0, 1) and
/// (s0 + (i + 1) h, T_{i+1}): each step's T belongs to the end of its segment.
/// With `wholeStepExponent` m (rate = 2^m: DeepShadowMapper::wholeStepExponent) the steps are
/// instead n = floor(L rate) whole ones of dt = 2^-m voxels, h = (s1 - s0) / (L rate) in
/// depth, and, where L rate is not whole, one partial step of (L rate - n) dt voxels up to
/// s1, its opacity taken at its midpoint: n + 1 or n + 2 points, the last at s1.
std::vector<DeepShadowPoint> sampleTransmittance(double s0, double s1, double voxelsPerDepth,
                                                 double rate,
                                                 const std::function<double(double)>& alpha,
                                                 std::optional<int> wholeStepExponent = std::nullopt);

/// The control points of one texel and how they were found.
struct DeepShadowCompression {
    /// What the texel's layers hold, in order (at most maxPoints; empty for no samples).
    std::vector<DeepShadowPoint> points;
    /// The points the greedy compression produced before the cap (>= points.size()).
    int pointsNeeded = 0;
    /// pointsNeeded > maxPoints: the layers ran out before the error bound was met.
    bool overflowed = false;
};

/// Compresses a sampled transmittance function (depths increasing, samples[0] the box entry
/// with T = 1) to control points with the greedy algorithm of Lokovic and Veach (2000):
///
/// - Each sample j gets the band [max(T_j - e, 0), min(T_j + e, 1)] (T_j clamped to [0,1],
///   e = errorBound, NaN or negative taken as 0). From the current origin (the last control
///   point) the range [lo, hi] of slopes whose line passes through the band of every sample
///   since the origin is narrowed sample by sample.
/// - When sample j would empty the range, the segment ends at the previous sample k: a
///   control point at depth d_k on the line whose slope is the one to (d_k, T_k) clamped to
///   [lo, hi] (its value clamped to k's band against rounding), and the next segment starts
///   there with sample j. After the last sample the segment ends there the same way. Every
///   sample between two control points is thus within e of the line between them.
/// - Two rules drop points that change no lookup: a point with T = 1 replaces a first point
///   with T = 1 (lookups give 1 before the first point), and a last point with the same T as
///   the one before it is left out (the last T holds beyond the last point).
/// - A sample at the origin's depth (rounding) is skipped.
///
/// Overflow, when the compression needs more than maxPoints (>= 1; smaller counts as 1)
/// points: the first maxPoints - 1 points are kept and the last layer gets the ray's final
/// sample (depth, T) exactly, so the function is exact up to point maxPoints - 1, at the end
/// of the ray and beyond it, and the one straight segment in between may miss the bound.
/// `overflowed` is set (the DeepShadowMapper counts these texels). With errorBound 0 every
/// sample off the line of its neighbours needs a point: the cap ends it.
DeepShadowCompression compressTransmittance(const std::vector<DeepShadowPoint>& samples,
                                            double errorBound, int maxPoints);

/// The stored layers of a texel: `points`, then (kDeepShadowUnused, T of the last point) up
/// to `layers` entries ((kDeepShadowUnused, 1) throughout for no points: a missed ray).
std::vector<DeepShadowPoint> deepShadowLayers(const std::vector<DeepShadowPoint>& points,
                                              int layers);

/// The transmittance at `depth` of a texel's layers (or of its points alone), exactly as
/// deepShadowTexel does: 1 up to the first point, linear between consecutive points (the
/// value of the later point where they share a depth), the last point's T after it.
double evaluateDeepShadow(const std::vector<DeepShadowPoint>& layers, double depth);

/// max |evaluateDeepShadow(points, d_j) - T_j| over the samples.
double maxDeepShadowError(const std::vector<DeepShadowPoint>& points,
                          const std::vector<DeepShadowPoint>& samples);

}  // namespace lucent
