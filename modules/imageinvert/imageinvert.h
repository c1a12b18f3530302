#pragma once
#include <memory>

#include "core/datatypes.h"
#include "core/gl/glbuffer.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

/// Plugin example: inverts the color of an image, keeping its alpha.
/// Inport image, Outport image (premultiplied: rgb' = a * amount * (1 - rgb / a) + ...).
/// Properties:
///   amount  0 keeps the image, 1 inverts it fully (default 1).
class ImageInvert : public Processor {
    LUCENT_PROCESSOR(ImageInvert, "ImageInvert", "Image Processing",
                     "Inverts image colors (example plugin)")
public:
    ImageInvert();
    void initialize(ProcessContext& ctx) override;
    void process(ProcessContext& ctx) override;

    Inport<RenderTarget> input{"input", "image to invert"};
    Outport<RenderTarget> output{"output", "inverted image"};
    FloatProperty amount;

private:
    std::unique_ptr<VertexArray> empty_;
    std::shared_ptr<RenderTarget> target_;
};

}  // namespace lucent
