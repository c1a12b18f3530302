// lucent compare: image error metrics between two images.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "apps/lucent/cli.h"
#include "core/error.h"
#include "core/image/imageio.h"
#include "core/image/metrics.h"
#include "core/json.h"

namespace lucent::cli {

namespace {
/// RGB as opaque RGBA, so that an image from another renderer (often RGB) compares with
/// Lucent's RGBA output.
Image opaqueRGBA(const Image& rgb) {
    Image out(rgb.width, rgb.height, 4);
    for (std::size_t i = 0, n = std::size_t(rgb.width) * std::size_t(rgb.height); i < n; ++i) {
        for (int c = 0; c < 3; ++c) out.pixels[i * 4 + std::size_t(c)] = rgb.pixels[i * 3 + std::size_t(c)];
        out.pixels[i * 4 + 3] = 1.0f;
    }
    return out;
}
}  // namespace

int compareCommand(Args& args) {
    std::vector<std::string> files;
    std::string diff;
    double scale = 0.0;
    bool json = false;
    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << "usage: lucent compare A B [--diff HEATMAP.png] [--scale E] [--json]\n\n"
                         "Compares two images of equal size over RGBA: RMSE, PSNR (dB, signal range\n"
                         "[0,1]; inf for identical images), mean SSIM, largest absolute channel\n"
                         "difference, and the count of pixels with NaN/Inf in either image. An RGB\n"
                         "image compares with an RGBA one as opaque (alpha 1).\n"
                         "  --diff FILE  write a color-mapped error image (black: no error, white:\n"
                         "               the largest error or --scale; green: non-finite pixels)\n"
                         "  --scale E    error that maps to white (default: the largest error)\n"
                         "  --json       one JSON object: rmse, psnr (null when inf), ssim, max_abs,\n"
                         "               nan_pixels, pixels\n";
            return 0;
        } else if (args.flag("--diff")) diff = args.value("--diff");
        else if (args.flag("--scale")) scale = parseNumber(args.value("--scale"), "--scale");
        else if (args.toggle("--json")) json = true;
        else if (args.peek().rfind("-", 0) == 0) args.unknown();
        else if (files.size() < 2) files.push_back(args.positional());
        else args.unknown();
    }
    if (files.size() != 2) throw UsageError("needs two images A and B");
    if (scale < 0.0) throw UsageError("--scale must not be negative");
    Image a = readImage(files[0]);
    Image b = readImage(files[1]);
    if (a.channels == 3 && b.channels == 4) a = opaqueRGBA(a);
    if (a.channels == 4 && b.channels == 3) b = opaqueRGBA(b);
    ImageMetrics m;
    try {
        m = compareImages(a, b);
    } catch (const Error& e) {
        throw Error(files[0] + " vs " + files[1] + ": " + e.what());
    }
    if (!diff.empty()) writeImage(diff, errorHeatmap(a, b, scale));
    if (json) {
        JsonWriter w;
        w.beginObject();
        w.key("a").value(files[0]).key("b").value(files[1]);
        w.key("rmse").value(m.rmse).key("psnr").value(m.psnr).key("ssim").value(m.ssim);
        w.key("max_abs").value(m.maxAbs);
        w.key("nan_pixels").value(static_cast<long long>(m.nanPixels));
        w.key("pixels").value(static_cast<long long>(m.pixels));
        if (!diff.empty()) w.key("diff").value(diff);
        w.endObject();
        std::cout << w.str() << "\n";
    } else {
        std::printf("rmse       %.6g\npsnr       %s dB\nssim       %.6f\nmax_abs    %.6g\n"
                    "nan_pixels %zu of %zu\n",
                    m.rmse, std::isinf(m.psnr) ? "inf" : std::to_string(m.psnr).c_str(), m.ssim,
                    m.maxAbs, m.nanPixels, m.pixels);
        if (!diff.empty()) std::printf("wrote %s\n", diff.c_str());
    }
    return 0;
}

}  // namespace lucent::cli
