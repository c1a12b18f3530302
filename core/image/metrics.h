#pragma once
// Image error metrics over RGBA, the measuring stick for every quality knob.
#include <cstddef>

#include "core/image/image.h"

namespace lucent {

struct ImageMetrics {
    double rmse = 0.0;     // sqrt(mean squared error) over all channels of finite pixels
    double psnr = 0.0;     // 10 log10(1 / MSE) for signals in [0,1]; +inf for identical images
    double ssim = 1.0;     // mean SSIM (Wang et al. 2004: 11x11 Gaussian, sigma 1.5), channel mean
    double maxAbs = 0.0;   // largest absolute channel difference
    std::size_t nanPixels = 0;  // pixels with a NaN or Inf channel in either image
    std::size_t pixels = 0;
};

/// Compares two images of equal size and channel count (throws Error otherwise). Pixels with
/// non-finite channels are counted and left out of the other metrics.
ImageMetrics compareImages(const Image& a, const Image& b);

/// Per-pixel largest absolute channel difference, color-mapped (black, purple, orange,
/// yellow, white) with `scale` mapping to white; non-finite pixels are green. scale <= 0
/// uses the largest difference.
Image errorHeatmap(const Image& a, const Image& b, double scale = 0.0);

}  // namespace lucent
