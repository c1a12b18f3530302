#include "processors/referenceraycaster.h"

#include <algorithm>
#include <vector>

#include "core/error.h"
#include "core/reference/referencecache.h"
#include "core/reference/referencerenderer.h"
#include "processors/raycaster.h"

namespace lucent {

ReferenceRaycaster::ReferenceRaycaster()
    : RaycastingProperties(Role::Reference),
      referenceRate("referenceRate", "Reference rate", "Samples per voxel length of the reference",
                    32.0f, 1.0f, 1024.0f, InvalidationLevel::InvalidParameters),
      referenceGradient("referenceGradient", "Reference gradient",
                        "analytic for smooth procedural volumes, or central differences",
                        {{"analytic", "Analytic"}, {"central", "Central differences"}}, "analytic",
                        InvalidationLevel::InvalidParameters),
      referenceShadowRate("referenceShadowRate", "Reference shadow rate",
                          "Samples per voxel length of the reference's shadow rays", 16.0f, 1.0f,
                          1024.0f, InvalidationLevel::InvalidParameters),
      threads("threads", "Threads", "Worker threads (0: all cores)", 0, 0, 64),
      cache("cache", "Cache", "Read and write the on-disk reference cache", true) {
    addPort(volume);
    addPort(entry);
    addPort(exit);
    addPort(tf);
    addPort(gradients);
    addPort(shadowMap);
    addPort(deepShadowMap);
    addPort(shadowVolume);
    addPort(colorBleeding);
    addPort(image);
    for (Property* p : std::initializer_list<Property*>{
             &samplingRate, &referenceRate, &referenceGradient, &ertThreshold, &background, &camera, &shading,
             &ambient, &diffuse, &specular, &lighting, &ka, &kd, &ks, &shininess, &light, &gradient,
             &gradientSource, &shadows, &shadowSamplingRate, &shadowThreshold, &shadowBias,
             &referenceShadowRate, &emptySpaceSkipping, &emptySpaceMode, &skipEmptyPixels,
             &countSamples, &threads, &cache})
        addProperty(*p);
    for (Property* p : rt.all()) addProperty(*p);
    referenceRate.setQualityKnob();
    referenceShadowRate.setQualityKnob();
}

void ReferenceRaycaster::process(ProcessContext& ctx) {
    auto vol = volume.data();
    auto tfData = tf.data();
    ReferenceScene scene{.volume = *vol, .tf = *tfData};
    scene.camera = camera.get();
    scene.size = ctx.imageSize;
    scene.samplingRate = referenceRate.get();
    scene.background = glm::dvec4(background.get());
    scene.shading = shading.get() == "phong" ? ReferenceShadingMode::Phong : ReferenceShadingMode::None;
    scene.phong.ambient = ambient.get();
    scene.phong.diffuse = diffuse.get();
    scene.phong.specular = specular.get();
    scene.phong.ka = ka.get();
    scene.phong.kd = kd.get();
    scene.phong.ks = ks.get();
    scene.phong.shininess = shininess.get();
    scene.phong.light = light.get();
    scene.gradientSource = gradientSource.get() == "alpha" ? ReferenceGradientSource::Alpha
                                                           : ReferenceGradientSource::Data;
    scene.gradientMode = referenceGradient.get() == "central" ? ReferenceGradientMode::Central
                                                              : ReferenceGradientMode::Analytic;
    const std::string& sm = shadows.get();
    scene.shadows.mode = sm == "none" ? ReferenceShadowMode::None
                         : (sm == "opaqueRays" || sm == "shadowMap") ? ReferenceShadowMode::Opaque
                                                                     : ReferenceShadowMode::Alpha;
    if (sm != "none" && scene.shading != ReferenceShadingMode::Phong)
        throw Error("shadows '" + sm + "' need shading 'phong' (shadows dim the diffuse and "
                    "specular light)");
    scene.shadows.threshold = shadowThreshold.get();
    scene.shadows.bias = shadowBias.get();
    scene.shadows.rate = referenceShadowRate.get();
    scene.rayTracing.depth = rt.depth.get();
    scene.rayTracing.iso = rt.hit.get() == "iso";
    scene.rayTracing.hitValue = scene.rayTracing.iso ? rt.isoValue.get() : rt.hitThreshold.get();
    scene.rayTracing.reflectivity = rt.effectiveReflectivity();
    scene.rayTracing.transmissivity = rt.effectiveTransmissivity();
    scene.rayTracing.indexOutside = rt.indexOutside.get();
    scene.rayTracing.indexInside = rt.indexInside.get();
    for (const IndexRegion& r : parseIndexRegions(rt.indexRegions.get()))
        scene.rayTracing.indexRegions.push_back({r.lo, r.hi, r.n});
    scene.rayTracing.environmentGradient = rt.environment.get() == "gradient";
    scene.rayTracing.sky = glm::dvec4(rt.skyColor.get());
    scene.threads = threads.get() > 0 ? threads.get() : defaultReferenceThreads();

    Image img;
    lastCacheHit_ = false;
    lastCacheWarning_.clear();
    if (cache.get()) {
        ReferenceResult r = renderReferenceCached(scene);
        img = std::move(r.image);
        lastCacheHit_ = r.cacheHit;
        lastCacheWarning_ = std::move(r.cacheWarning);
    } else {
        img = renderReference(scene);
    }

    // GL wants the bottom row first; Image rows run from the top.
    std::vector<float> rows(img.pixels.size());
    const std::size_t rowFloats = std::size_t(img.width) * 4;
    for (int y = 0; y < img.height; ++y)
        std::copy_n(img.pixels.begin() + std::ptrdiff_t(std::size_t(img.height - 1 - y) * rowFloats),
                    rowFloats, rows.begin() + std::ptrdiff_t(std::size_t(y) * rowFloats));
    if (!target_) target_ = std::make_shared<RenderTarget>(scene.size);
    else target_->resize(scene.size);
    target_->clear();
    // The render target hands out its texture as const; the upload goes through its id.
    glTextureSubImage2D(target_->color().id(), 0, 0, 0, img.width, img.height, GL_RGBA, GL_FLOAT,
                        rows.data());
    image.setData(target_);
}

}  // namespace lucent
