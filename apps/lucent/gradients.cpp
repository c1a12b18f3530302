// lucent gradients: each gradient estimator against the analytic gradient of a procedural
// volume (angular error, length error, cost of precomputing it).
#include <cstdio>
#include <iostream>

#include "apps/lucent/cli.h"
#include "core/error.h"
#include "core/evaluator.h"
#include "core/io/volumeio.h"
#include "core/json.h"
#include "core/network.h"
#include "core/reference/gradienterror.h"
#include "core/strutil.h"
#include "processors/gradientprecompute.h"
#include "processors/volumesource.h"

namespace lucent::cli {

int gradientsCommand(Args& args) {
    std::string shape = "marschner-lobb";
    int size = 64;
    std::string type = "uint8";
    bool json = false;
    GLBackend backend = GLBackend::OSMesa;
    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << "usage: lucent gradients [--shape S] [--size N] [--type T] [--gl B] [--json]\n\n"
                         "Computes every gradient estimator (forward, backward, central, sobel,\n"
                         "filteredSobel) at the voxel centres of a procedural volume on the GPU\n"
                         "(GradientPrecompute) and compares them with the analytic gradient:\n"
                         "mean and max angle, mean relative length error, and the time to\n"
                         "precompute. Voxels within 3 of the faces are left out (every estimator\n"
                         "is clamped there).\n"
                         "  --shape S  sphere, torus or marschner-lobb (default marschner-lobb)\n"
                         "  --size N   edge length in voxels (8..512, default 64; the float32\n"
                         "             gradients of 512^3 take 2 GiB of GPU memory)\n"
                         "  --type T   uint8 (default), uint16, int16, float32\n";
            return 0;
        } else if (args.flag("--shape")) shape = args.value("--shape");
        else if (args.flag("--size")) size = parsePositiveInt(args.value("--size"), "--size", 512);
        else if (args.flag("--type")) type = args.value("--type");
        else if (args.toggle("--json")) json = true;
        else if (args.flag("--gl")) backend = parseGLOption(args.value("--gl"));
        else args.unknown();
    }
    if (shape != "sphere" && shape != "torus" && shape != "marschner-lobb")
        throw UsageError("--shape: '" + shape + "' has no analytic gradient (allowed: sphere, "
                         "torus, marschner-lobb)");
    if (size < 8) throw UsageError("--size: at least 8 voxels (3 on each side are left out)");

    Runtime rt;
    rt.loadPlugins({});
    rt.startGL(backend);
    JsonWriter w;
    if (json) w.beginObject().key("shape").value(shape).key("size").value(size).key("type")
                  .value(type).key("methods").beginArray();
    else
        std::printf("%s %d^3 %s\n%-14s %10s %10s %12s %14s\n", shape.c_str(), size, type.c_str(),
                    "method", "mean_deg", "max_deg", "length_err", "precompute_ms");
    {
        Network net;
        auto& src = static_cast<VolumeSource&>(net.addProcessor(rt.registry.create("VolumeSource"), "source"));
        src.generator.set(shape);
        src.size.set(size);
        try {
            src.voxelType.set(type);
        } catch (const ValueError& e) {
            throw UsageError(std::string("--type: ") + e.what());
        }
        auto& pre = static_cast<GradientPrecompute&>(
            net.addProcessor(rt.registry.create("GradientPrecompute"), "gradients"));
        pre.format.set("float32");
        net.connect(src.volume, pre.volume);
        Evaluator ev(net, rt.gl.get(), rt.shaders.get());
        for (auto& opt : pre.method.options()) {
            pre.method.set(opt.key);
            auto rep = ev.evaluate({&pre});
            if (!rep.ok()) throw Error(rep.errors.front());
            auto vol = src.volume.data();
            glm::dvec2 range = vol->dataRange();
            double scale = vol->textureValueScale() / (range.y - range.x);
            auto g = pre.gradients.data()->texture->readFloats(4);
            GradientError e = compareWithAnalyticGradient(shape, vol->dims(), g, 4, scale);
            double ms = rep.find("gradients")->cpuMs;
            if (json) {
                w.beginObject().key("method").value(opt.key).key("mean_deg").value(e.meanDegrees)
                    .key("max_deg").value(e.maxDegrees).key("length_err").value(e.meanRelativeLength)
                    .key("voxels").value(static_cast<long long>(e.voxels))
                    .key("precompute_ms").value(ms).endObject();
            } else {
                std::printf("%-14s %10.3f %10.3f %12.4f %14.2f\n", opt.key.c_str(), e.meanDegrees,
                            e.maxDegrees, e.meanRelativeLength, ms);
            }
        }
    }
    rt.shaders->clear();
    if (json) {
        w.endArray().endObject();
        std::cout << w.str() << "\n";
    }
    return 0;
}

}  // namespace lucent::cli
