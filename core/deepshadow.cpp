#include "core/deepshadow.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lucent {

namespace {

double clamp01(double v) { return v > 0.0 ? std::min(v, 1.0) : 0.0; }  // NaN -> 0

/// The values a line may take at a sample of transmittance T.
struct Band {
    double lo, hi;
};
Band band(double T, double e) {
    double t = clamp01(T);
    return {std::max(t - e, 0.0), std::min(t + e, 1.0)};
}

/// Collects control points with the two rules that drop points no lookup can tell apart
/// (see compressTransmittance); the GLSL twin is storePoint in deepshadowmapper.comp.
struct PointList {
    std::vector<DeepShadowPoint> points;
    void add(const DeepShadowPoint& p, bool last) {
        if (last && !points.empty() && p.T == points.back().T) return;
        if (points.size() == 1 && points[0].T == 1.0 && p.T == 1.0) {
            points[0] = p;
            return;
        }
        points.push_back(p);
    }
};

}  // namespace

std::vector<DeepShadowPoint> sampleTransmittance(double s0, double s1, double voxelsPerDepth,
                                                 double rate,
                                                 const std::function<double(double)>& alpha,
                                                 std::optional<int> wholeStepExponent) {
    const double L = (s1 - s0) * voxelsPerDepth;
    std::vector<DeepShadowPoint> samples{{s0, 1.0}};
    // n steps of h in depth and dt voxel lengths: whole steps of 2^-m voxels (the rest of the
    // ray one partial step after them), or the ray divided evenly.
    int n = 0;
    double h = 0.0, dt = 0.0, total = 0.0;
    if (wholeStepExponent) {
        total = L * rate;
        if (!(total > 0.0)) return samples;
        n = int(std::floor(total));
        h = (s1 - s0) / total;
        dt = std::ldexp(1.0, -*wholeStepExponent);
    } else {
        const double nd = std::ceil(L * rate);
        n = !(nd >= 1.0) ? 1 : nd >= double(kDeepShadowMaxSteps) ? kDeepShadowMaxSteps : int(nd);
        h = (s1 - s0) / double(n);
        dt = L / double(n);
    }
    samples.reserve(std::size_t(n) + 2);
    double T = 1.0;
    // One step: opacity at depth `mid`, T at its end `end`.
    auto step = [&](double mid, double end, double voxels) {
        const double a = alpha(mid);
        if (a > 0.0) T *= std::pow(std::max(1.0 - a, 0.0), voxels);
        samples.push_back({end, T});
    };
    for (int i = 0; i < n; ++i) step(s0 + (double(i) + 0.5) * h, s0 + double(i + 1) * h, dt);
    if (wholeStepExponent && total > double(n))
        step(0.5 * (s0 + double(n) * h + s1), s1, (total - double(n)) * dt);
    return samples;
}

DeepShadowCompression compressTransmittance(const std::vector<DeepShadowPoint>& samples,
                                            double errorBound, int maxPoints) {
    DeepShadowCompression out;
    if (samples.empty()) return out;
    maxPoints = std::max(maxPoints, 1);
    const double e = errorBound > 0.0 ? errorBound : 0.0;
    const double inf = std::numeric_limits<double>::infinity();

    PointList list;
    DeepShadowPoint origin{samples[0].depth, clamp01(samples[0].T)};
    list.add(origin, false);
    double lo = -inf, hi = inf;  // feasible slopes from the origin
    std::size_t last = 0;        // the last sample on the open segment
    bool open = false;           // the segment from the origin has a sample
    // The end of the open segment at sample k: the slope to k's own value, kept feasible.
    auto endAt = [&](std::size_t k) {
        double dd = samples[k].depth - origin.depth;
        double slope = std::clamp((clamp01(samples[k].T) - origin.T) / dd, lo, hi);
        Band b = band(samples[k].T, e);
        return DeepShadowPoint{samples[k].depth, std::clamp(origin.T + slope * dd, b.lo, b.hi)};
    };
    for (std::size_t j = 1; j < samples.size(); ++j) {
        double dd = samples[j].depth - origin.depth;
        if (!(dd > 0.0)) continue;
        Band b = band(samples[j].T, e);
        double l = std::max(lo, (b.lo - origin.T) / dd);
        double h = std::min(hi, (b.hi - origin.T) / dd);
        if (open && !(l <= h)) {
            origin = endAt(last);
            list.add(origin, false);
            lo = -inf;
            hi = inf;
            open = false;
            dd = samples[j].depth - origin.depth;
            if (!(dd > 0.0)) continue;
            l = (b.lo - origin.T) / dd;
            h = (b.hi - origin.T) / dd;
        }
        lo = l;
        hi = h;
        last = j;
        open = true;
    }
    if (open) list.add(endAt(last), true);

    out.pointsNeeded = int(list.points.size());
    if (out.pointsNeeded <= maxPoints) {
        out.points = std::move(list.points);
    } else {
        out.overflowed = true;
        out.points.assign(list.points.begin(), list.points.begin() + (maxPoints - 1));
        out.points.push_back({samples.back().depth, clamp01(samples.back().T)});
    }
    return out;
}

std::vector<DeepShadowPoint> deepShadowLayers(const std::vector<DeepShadowPoint>& points,
                                              int layers) {
    std::size_t kept = std::min(points.size(), std::size_t(std::max(layers, 0)));
    std::vector<DeepShadowPoint> out(points.begin(), points.begin() + kept);
    double lastT = out.empty() ? 1.0 : out.back().T;
    while (int(out.size()) < layers) out.push_back({double(kDeepShadowUnused), lastT});
    return out;
}

double evaluateDeepShadow(const std::vector<DeepShadowPoint>& layers, double d) {
    DeepShadowPoint prev{-1e30, 1.0};
    for (std::size_t k = 0; k < layers.size(); ++k) {
        const DeepShadowPoint& cp = layers[k];
        if (cp.depth >= d) {
            double span = cp.depth - prev.depth;
            if (k == 0 || !(span > 0.0)) return k == 0 ? 1.0 : cp.T;
            double w = std::clamp((d - prev.depth) / span, 0.0, 1.0);
            return prev.T * (1.0 - w) + cp.T * w;  // GLSL mix
        }
        prev = cp;
    }
    return prev.T;
}

double maxDeepShadowError(const std::vector<DeepShadowPoint>& points,
                          const std::vector<DeepShadowPoint>& samples) {
    double m = 0.0;
    for (const DeepShadowPoint& s : samples)
        m = std::max(m, std::abs(evaluateDeepShadow(points, s.depth) - s.T));
    return m;
}

}  // namespace lucent
