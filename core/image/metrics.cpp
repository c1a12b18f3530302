#include "core/image/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"

namespace lucent {

namespace {

void checkSame(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw Error("images differ in size: " + std::to_string(a.width) + "x" +
                    std::to_string(a.height) + "x" + std::to_string(a.channels) + " vs " +
                    std::to_string(b.width) + "x" + std::to_string(b.height) + "x" +
                    std::to_string(b.channels));
    if (a.width < 1 || a.height < 1) throw Error("cannot compare empty images");
}

bool finitePixel(const Image& img, int x, int y) {
    for (int c = 0; c < img.channels; ++c)
        if (!std::isfinite(img.at(x, y, c))) return false;
    return true;
}

/// Separable Gaussian blur of a single-channel plane with clamped borders.
std::vector<double> blur(const std::vector<double>& src, int w, int h) {
    constexpr int R = 5;
    constexpr double sigma = 1.5;
    double k[2 * R + 1], sum = 0.0;
    for (int i = -R; i <= R; ++i) sum += k[i + R] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& v : k) v /= sum;
    std::vector<double> tmp(src.size()), out(src.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = -R; i <= R; ++i) s += k[i + R] * src[std::size_t(y) * w + std::clamp(x + i, 0, w - 1)];
            tmp[std::size_t(y) * w + x] = s;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = -R; i <= R; ++i) s += k[i + R] * tmp[std::size_t(std::clamp(y + i, 0, h - 1)) * w + x];
            out[std::size_t(y) * w + x] = s;
        }
    return out;
}

}  // namespace

ImageMetrics compareImages(const Image& a, const Image& b) {
    checkSame(a, b);
    ImageMetrics m;
    const int w = a.width, h = a.height, nc = a.channels;
    m.pixels = std::size_t(w) * h;
    std::vector<char> valid(m.pixels);
    double sq = 0.0;
    std::size_t n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool ok = finitePixel(a, x, y) && finitePixel(b, x, y);
            valid[std::size_t(y) * w + x] = ok;
            if (!ok) {
                ++m.nanPixels;
                continue;
            }
            for (int c = 0; c < nc; ++c) {
                double d = double(a.at(x, y, c)) - double(b.at(x, y, c));
                sq += d * d;
                m.maxAbs = std::max(m.maxAbs, std::abs(d));
                ++n;
            }
        }
    double mse = n ? sq / double(n) : 0.0;
    m.rmse = std::sqrt(mse);
    m.psnr = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();

    // SSIM per channel (non-finite pixels replaced by 0 in both, so they do not poison the
    // windows around them), averaged over valid pixels and channels.
    const double C1 = 0.01 * 0.01, C2 = 0.03 * 0.03;
    double ssimSum = 0.0;
    std::size_t ssimN = 0;
    for (int c = 0; c < nc; ++c) {
        std::vector<double> x(m.pixels), yv(m.pixels), xx(m.pixels), yy(m.pixels), xy(m.pixels);
        for (std::size_t i = 0; i < m.pixels; ++i) {
            double va = valid[i] ? a.pixels[i * nc + c] : 0.0;
            double vb = valid[i] ? b.pixels[i * nc + c] : 0.0;
            x[i] = va;
            yv[i] = vb;
            xx[i] = va * va;
            yy[i] = vb * vb;
            xy[i] = va * vb;
        }
        auto mx = blur(x, w, h), my = blur(yv, w, h), sxx = blur(xx, w, h), syy = blur(yy, w, h),
             sxy = blur(xy, w, h);
        for (std::size_t i = 0; i < m.pixels; ++i) {
            if (!valid[i]) continue;
            double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i];
            double cxy = sxy[i] - mx[i] * my[i];
            ssimSum += ((2 * mx[i] * my[i] + C1) * (2 * cxy + C2)) /
                       ((mx[i] * mx[i] + my[i] * my[i] + C1) * (vx + vy + C2));
            ++ssimN;
        }
    }
    m.ssim = ssimN ? ssimSum / double(ssimN) : 1.0;
    return m;
}

Image errorHeatmap(const Image& a, const Image& b, double scale) {
    checkSame(a, b);
    const int w = a.width, h = a.height;
    std::vector<double> err(std::size_t(w) * h, -1.0);
    double maxErr = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!finitePixel(a, x, y) || !finitePixel(b, x, y)) continue;
            double e = 0.0;
            for (int c = 0; c < a.channels; ++c)
                e = std::max(e, std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c))));
            err[std::size_t(y) * w + x] = e;
            maxErr = std::max(maxErr, e);
        }
    if (!(scale > 0.0)) scale = maxErr > 0.0 ? maxErr : 1.0;
    // A perceptually ordered ramp (dark to bright) through these stops.
    static const float stops[5][3] = {
        {0.0f, 0.0f, 0.0f}, {0.45f, 0.1f, 0.55f}, {0.95f, 0.45f, 0.1f}, {1.0f, 0.9f, 0.2f}, {1.0f, 1.0f, 1.0f}};
    Image out(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double e = err[std::size_t(y) * w + x];
            float rgb[3] = {0.0f, 1.0f, 0.0f};  // non-finite: green
            if (e >= 0.0) {
                double t = std::clamp(e / scale, 0.0, 1.0) * 4.0;
                int i = std::min(int(t), 3);
                float f = float(t - i);
                for (int c = 0; c < 3; ++c) rgb[c] = stops[i][c] * (1 - f) + stops[i + 1][c] * f;
            }
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = rgb[c];
            out.at(x, y, 3) = 1.0f;
        }
    return out;
}

}  // namespace lucent
