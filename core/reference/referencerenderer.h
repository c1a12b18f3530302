#pragma once
// The converged CPU reference renderer: docs/shading-model.md evaluated in double precision,
// without early ray termination. Each effect is one piece: rays (referenceview.h),
// reconstruction, classification and gradients (referencefield.h), local illumination
// (referenceshading.h), and the integration along the ray below.
#include <cstdint>
#include <functional>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/image/image.h"
#include "core/light.h"
#include "core/reference/referencefield.h"
#include "core/reference/referenceraytracing.h"
#include "core/reference/referenceshading.h"
#include "core/reference/referenceshadows.h"

namespace lucent {

class Volume;
class TransferFunction;

enum class ReferenceShadingMode { None, Phong };

/// std::thread::hardware_concurrency(), at least 1.
int defaultReferenceThreads();

/// Everything a reference image depends on. The volume and transfer function are borrowed
/// for the duration of the call.
struct ReferenceScene {
    const Volume& volume;
    const TransferFunction& tf;
    Camera camera{};
    glm::ivec2 size{256, 256};
    /// Samples per voxel length; the default 32 is the converged setting (the midpoint
    /// rule's error falls as 1 / rate^2).
    double samplingRate = 32.0;
    /// Straight (not premultiplied) RGBA.
    glm::dvec4 background{0.0, 0.0, 0.0, 1.0};
    ReferenceShadingMode shading = ReferenceShadingMode::None;
    /// The Blinn-Phong terms, material and light (with shading Phong).
    ReferencePhong phong{};
    ReferenceGradientSource gradientSource = ReferenceGradientSource::Data;
    ReferenceGradientMode gradientMode = ReferenceGradientMode::Analytic;
    /// Exact shadows (referenceshadows.h), with Phong shading only. With shadows a ray also
    /// ends once 1 - A < 1e-9, which changes a pixel by less than 1e-9 of its brightest
    /// sample and saves the shadow rays of samples that cannot be seen.
    ReferenceShadows shadows{};
    /// Mirror reflection and refraction (referenceraytracing.h); depth 0 leaves them out.
    ReferenceRayTracing rayTracing{};
    /// Worker threads; <= 0 means defaultReferenceThreads(). The image does not depend on it.
    int threads = defaultReferenceThreads();
};

/// Called with the finished fraction in [0,1] from the calling thread, about ten times a
/// second and once with 1 at the end.
using ReferenceProgress = std::function<void(double fraction)>;

/// Throws ValueError for settings that have no image: size < 1, samplingRate not finite and
/// positive, shininess negative or not finite, ka/kd/ks or the background not finite, a
/// shadow rate not finite and positive, a shadow bias negative or not finite.
void validateReferenceScene(const ReferenceScene& scene);

/// The sample count of a path of `lengthVoxels` voxels: n = clamp(ceil(L rate), 1, 2^20).
std::int64_t referenceSampleCount(double lengthVoxels, double rate);

/// One pixel, (x, y) with y counted from the bottom row; returns the composited RGBA
/// (premultiplied: C and A after the background step):
///   t_i = t_entry + (t_exit - t_entry) (i + 0.5) / n, dt = L / n,
///   (c, a) = TF(clamp(s(t_i), 0, 1)), a' = 1 - (1 - a)^dt,
///   C += (1 - A) a' c_shaded, A += (1 - A) a',
///   then C += (1 - A) b B, A += (1 - A) b.
/// Samples with a' = 0 are skipped and the loop ends once 1 - A is exactly 0; neither changes
/// a bit of the result. A ray that misses the box gives the background.
glm::dvec4 renderReferencePixel(const ReferenceScene& scene, int x, int y);

/// The whole image, rows from the top (Image convention), RGBA float. Rows are shared out
/// to scene.threads workers; each pixel is computed alone, so the result is bit-identical
/// for any thread count. A progress bar goes to stderr when it is a terminal and the render
/// has run longer than a second; `progress` (optional) hears the same fractions.
Image renderReference(const ReferenceScene& scene, const ReferenceProgress& progress = {});

}  // namespace lucent
