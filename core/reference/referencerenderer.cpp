#include "core/reference/referencerenderer.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/reference/referenceview.h"
#include "core/strutil.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {

namespace {

constexpr std::int64_t kMaxSamples = std::int64_t(1) << 20;

/// What every pixel of one render shares, computed once.
struct PreparedScene {
    const ReferenceScene& scene;
    ReferenceView view;
    ReferenceField field;
    ReferencePhong phong;
    bool shaded;
    bool shadowed;
    ReferenceShadowLight shadowLight;
    glm::dmat3 worldToTextureDir;  // directions from world to texture space (ray tracing)

    explicit PreparedScene(const ReferenceScene& s)
        : scene(s), view(makeReferenceView(s.camera, s.volume, s.size)), field(s.volume),
          phong(s.phong),
          shaded(s.shading == ReferenceShadingMode::Phong),
          shadowed(shaded && s.shadows.mode != ReferenceShadowMode::None && (s.phong.diffuse || s.phong.specular)),
          shadowLight(referenceShadowLight(s.phong.light, view.textureToWorld)),
          worldToTextureDir(glm::inverse(glm::dmat3(view.textureToWorld))) {}
};

/// a' = 1 - (1 - a)^dt, evaluated as -expm1(dt log1p(-a)) so that small opacities and small
/// steps keep their precision; dt = 0 gives 0 (x^0 = 1), a = 1 gives 1 for any dt > 0.
double correctedOpacity(double a, double dt) {
    if (!(dt > 0.0) || !(a > 0.0)) return 0.0;
    if (a >= 1.0) return 1.0;
    return -std::expm1(dt * std::log1p(-a));
}

/// V = normalize(e - x) (perspective) or -viewDirection (orthographic, and at the eye itself).
glm::dvec3 viewVector(const ReferenceView& view, const glm::dvec3& x) {
    if (view.orthographic) return -view.viewDirection;
    glm::dvec3 d = view.eye - x;
    double len = glm::length(d);
    return len >= kReferenceTinyLength ? d / len : -view.viewDirection;
}

/// c_shaded of the sample at texture position t with TF color c (shading-model.md), seen
/// along view vector v (toward the viewer).
glm::dvec3 shadeSample(const PreparedScene& p, const glm::dvec3& t, const glm::dvec3& c,
                       const glm::dvec3& v) {
    glm::dvec3 x = glm::dvec3(p.view.textureToWorld * glm::dvec4(t, 1.0));
    glm::dvec3 g = referenceGradient(p.field, p.scene.tf, p.scene.gradientSource, t,
                                     p.scene.gradientMode);
    glm::dvec3 n;
    bool hasNormal = referenceNormal(p.view.normalMatrix, p.field.dims(), g, v, n);
    double visibility = 1.0;
    if (p.shadowed && hasNormal)
        visibility = referenceVisibility(p.field, p.scene.tf, p.shadowLight, p.scene.shadows, t);
    return referenceBlinnPhong(p.phong, c, hasNormal ? &n : nullptr, x, v, visibility);
}

/// Whether the sample with TF coordinate sv lies across the ray tracer's surface.
bool acrossSurface(const PreparedScene& p, double sv) {
    const ReferenceRayTracing& rt = p.scene.rayTracing;
    return rt.iso ? sv >= rt.hitValue : referenceClassify(p.scene.tf, sv).a >= rt.hitValue;
}

/// Bisections of a hit: far below any sample spacing.
constexpr int kHitRefineSteps = 60;

/// One ray from `start` along `dir` (texture space, start + dir the box exit), composited
/// with the background or environment; at the first hit of a generation below the depth it
/// spawns the reflected and refracted rays (docs/raytracing.md):
///   C = C_front + (1 - A_front) ((1 - r - t) C_behind + r C_reflected + t C_refracted).
/// primary: the camera's view vector for shading (as the Raycaster), else -dir.
glm::dvec4 traceRay(const PreparedScene& p, const glm::dvec3& start, const glm::dvec3& dir,
                    bool inside, int generation) {
    const ReferenceScene& s = p.scene;
    const ReferenceRayTracing& rt = s.rayTracing;
    const bool primary = generation == 0;
    glm::dvec3 worldDir = glm::dmat3(p.view.textureToWorld) * dir;
    glm::dvec4 env = rt.depth > 0 ? referenceEnvironment(rt, s.background, worldDir) : s.background;
    glm::dvec3 color(0.0);
    double alpha = 0.0;
    double lengthVoxels = glm::length(dir * p.field.dims());
    const bool spawn = generation < rt.depth;
    bool spawned = false;
    glm::dvec3 frontColor(0.0);
    double frontAlpha = 0.0, through = 1.0;
    glm::dvec4 secondary(0.0);
    glm::dvec3 backV = glm::length(worldDir) > 0.0 ? -worldDir / glm::length(worldDir)
                                                   : -p.view.viewDirection;
    if (primary || lengthVoxels > 1e-6) {
        std::int64_t n = referenceSampleCount(lengthVoxels, s.samplingRate);
        double dt = lengthVoxels / double(n);
        double previous = 0.0;
        for (std::int64_t i = 0; i < n; ++i) {
            double u = (double(i) + 0.5) / double(n);
            glm::dvec3 t = start + dir * u;
            double sv = p.field.tfCoordinate(t);
            if (spawn && !spawned) {
                if (acrossSurface(p, sv) != inside) {
                    double a = previous, b = u;
                    for (int k = 0; k < kHitRefineSteps; ++k) {
                        double m = 0.5 * (a + b);
                        if (acrossSurface(p, p.field.tfCoordinate(start + dir * m)) != inside) b = m;
                        else a = m;
                    }
                    spawned = true;
                    frontColor = color;
                    frontAlpha = alpha;
                    glm::dvec3 pa = start + dir * a, pb = start + dir * b;
                    glm::dvec3 g = referenceGradient(p.field, s.tf, s.gradientSource, pb, s.gradientMode);
                    glm::dvec3 gw = p.view.normalMatrix * (g * p.field.dims());
                    double eta = referenceRefractionIndex(rt, p.field.tfCoordinate(pa), inside) /
                                 referenceRefractionIndex(rt, p.field.tfCoordinate(pb), !inside);
                    ReferenceBounce bounce;
                    if (glm::length(g) >= kReferenceZeroGradient) bounce = referenceBounce(worldDir, gw, eta);
                    if (bounce.surface) {
                        through = std::max(1.0 - rt.reflectivity - rt.transmissivity, 0.0);
                        auto child = [&](const glm::dvec3& o, const glm::dvec3& w, bool side) {
                            glm::dvec3 d = p.worldToTextureDir * w;
                            double s0, s1;
                            glm::dvec3 o2 = glm::clamp(o, glm::dvec3(0.0), glm::dvec3(1.0));
                            if (!clipToUnitBox(o2, d, s0, s1)) s1 = 0.0;
                            return traceRay(p, o2, d * std::max(s1, 0.0), side, generation + 1);
                        };
                        if (rt.reflectivity > 0.0)
                            secondary += rt.reflectivity * child(pa, bounce.reflected, inside);
                        if (rt.transmissivity > 0.0)
                            secondary += rt.transmissivity *
                                         (bounce.total ? child(pa, bounce.refracted, inside)
                                                       : child(pb, bounce.refracted, !inside));
                    }
                    if (through == 0.0) break;
                } else {
                    previous = u;
                }
            }
            glm::dvec4 rgba = referenceClassify(s.tf, sv);
            double a = correctedOpacity(rgba.a, dt);
            if (a == 0.0) continue;
            glm::dvec3 c(rgba);
            if (p.shaded) {
                glm::dvec3 x = glm::dvec3(p.view.textureToWorld * glm::dvec4(t, 1.0));
                c = shadeSample(p, t, c, primary ? viewVector(p.view, x) : backV);
            }
            double w = (1.0 - alpha) * a;
            color += w * c;
            alpha += w;
            // 1 - A = 0 makes every later weight 0: stopping changes no bit.
            if (1.0 - alpha <= 0.0) break;
            if (p.shadowed && 1.0 - alpha < 1e-9) break;
        }
    }
    double rest = (1.0 - alpha) * env.a;
    glm::dvec4 result(color + rest * glm::dvec3(env), alpha + rest);
    if (spawned) {
        glm::dvec4 front(frontColor, frontAlpha);
        result = front + through * (result - front) + (1.0 - frontAlpha) * secondary;
    }
    return result;
}

glm::dvec4 integratePixel(const PreparedScene& p, int x, int y) {
    const ReferenceScene& s = p.scene;
    ReferenceRay ray = referenceRay(p.view, x, y);
    if (!ray.hit) {
        glm::dvec4 env = s.background;
        glm::dvec3 origin, d;
        // The environment in the pixel's direction, as the GPU's primary pass.
        if (s.rayTracing.depth > 0 && referencePixelRay(p.view, x, y, origin, d))
            env = referenceEnvironment(s.rayTracing, s.background,
                                       glm::dmat3(p.view.textureToWorld) * d);
        return glm::dvec4(glm::dvec3(env) * env.a, env.a);
    }
    return traceRay(p, ray.entry, ray.exit - ray.entry, false, 0);
}

/// Double to float without NaN or Inf: NaN becomes 0, magnitudes clamp to FLT_MAX.
float finiteFloat(double v) {
    if (std::isnan(v)) return 0.0f;
    constexpr double m = std::numeric_limits<float>::max();
    return float(std::clamp(v, -m, m));
}

void drawProgressBar(double fraction, double seconds) {
    constexpr int width = 30;
    int filled = int(std::clamp(fraction, 0.0, 1.0) * width + 0.5);
    std::string bar(std::size_t(filled), '#');
    bar.resize(width, ' ');
    std::fprintf(stderr, "\rreference [%s] %3d%% %6.1f s", bar.c_str(), int(fraction * 100.0 + 0.5),
                 seconds);
    std::fflush(stderr);
}

bool finite(const glm::dvec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace

int defaultReferenceThreads() {
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

void validateReferenceScene(const ReferenceScene& s) {
    if (s.size.x < 1 || s.size.y < 1)
        throw ValueError("reference: image size must be positive, got " + std::to_string(s.size.x) +
                         "x" + std::to_string(s.size.y));
    if (!std::isfinite(s.samplingRate) || !(s.samplingRate > 0.0))
        throw ValueError("reference: sampling rate must be positive and finite, got " +
                         formatDouble(s.samplingRate));
    if (!std::isfinite(s.phong.shininess) || s.phong.shininess < 0.0)
        throw ValueError("reference: shininess must be >= 0 and finite, got " +
                         formatDouble(s.phong.shininess));
    if (!std::isfinite(s.phong.ka) || !std::isfinite(s.phong.kd) || !std::isfinite(s.phong.ks))
        throw ValueError("reference: ka, kd and ks must be finite");
    if (!finite(s.background)) throw ValueError("reference: the background must be finite");
    if (!std::isfinite(s.shadows.rate) || !(s.shadows.rate > 0.0))
        throw ValueError("reference: shadow rate must be positive and finite, got " +
                         formatDouble(s.shadows.rate));
    if (!std::isfinite(s.shadows.bias) || s.shadows.bias < 0.0)
        throw ValueError("reference: shadow bias must be >= 0 and finite, got " +
                         formatDouble(s.shadows.bias));
    if (!std::isfinite(s.shadows.threshold))
        throw ValueError("reference: shadow threshold must be finite");
    validateReferenceRayTracing(s.rayTracing);
    glm::ivec3 d = s.volume.dims();
    if (d.x < 1 || d.y < 1 || d.z < 1) throw ValueError("reference: the volume is empty");
}

std::int64_t referenceSampleCount(double lengthVoxels, double rate) {
    double n = std::ceil(lengthVoxels * rate);
    if (!(n >= 1.0)) return 1;  // also NaN
    if (n >= double(kMaxSamples)) return kMaxSamples;
    return std::int64_t(n);
}

glm::dvec4 renderReferencePixel(const ReferenceScene& scene, int x, int y) {
    validateReferenceScene(scene);
    PreparedScene p(scene);
    return integratePixel(p, x, y);
}

Image renderReference(const ReferenceScene& scene, const ReferenceProgress& progress) {
    validateReferenceScene(scene);
    const PreparedScene p(scene);
    const int w = scene.size.x, h = scene.size.y;
    Image image(w, h, 4);
    int threads = scene.threads > 0 ? scene.threads : defaultReferenceThreads();
    threads = std::clamp(threads, 1, h);

    std::atomic<int> nextRow{0};
    std::atomic<int> rowsDone{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex mutex;
    std::condition_variable rowFinished;

    auto worker = [&] {
        try {
            for (int row; !failed && (row = nextRow.fetch_add(1)) < h;) {
                // Image rows run from the top; the model's y from the bottom.
                int y = h - 1 - row;
                float* dst = image.pixels.data() + std::size_t(row) * std::size_t(w) * 4;
                for (int x = 0; x < w; ++x) {
                    glm::dvec4 c = integratePixel(p, x, y);
                    for (int k = 0; k < 4; ++k) dst[std::size_t(x) * 4 + std::size_t(k)] = finiteFloat(c[k]);
                }
                if (rowsDone.fetch_add(1) + 1 == h) {
                    std::lock_guard lock(mutex);
                    rowFinished.notify_all();
                }
            }
        } catch (...) {
            std::lock_guard lock(mutex);
            if (!error) error = std::current_exception();
            failed = true;
            rowFinished.notify_all();
        }
    };

    auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const bool terminal = ::isatty(2) == 1;
    bool barShown = false;
    std::vector<std::thread> pool;
    pool.reserve(std::size_t(threads));
    for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
    for (bool done = false; !done;) {
        {
            std::unique_lock lock(mutex);
            done = rowFinished.wait_for(lock, std::chrono::milliseconds(100),
                                        [&] { return failed || rowsDone.load() == h; });
        }
        if (done) break;
        double fraction = double(rowsDone.load()) / double(h);
        if (progress) progress(fraction);
        if (terminal && elapsed() > 1.0) {
            drawProgressBar(fraction, elapsed());
            barShown = true;
        }
    }
    for (auto& t : pool) t.join();
    if (barShown) {
        drawProgressBar(failed ? double(rowsDone.load()) / double(h) : 1.0, elapsed());
        std::fputc('\n', stderr);
    }
    if (error) std::rethrow_exception(error);
    if (progress) progress(1.0);
    return image;
}

}  // namespace lucent
