#pragma once
#include <memory>

#include "core/datatypes.h"
#include "core/gl/glbuffer.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

class Program;

/// Front-to-back direct volume rendering between entry and exit points, with opacity
/// correction for the sampling rate and early ray termination.
/// Inports  volume, entry, exit (from EntryExitPoints), tf (transfer function).
/// Outport  image: RGBA32F, color premultiplied by alpha; depth of the first contributing
///          sample.
/// Properties:
///   samplingRate  samples per voxel length (0.01..64, default 2). Cost grows linearly;
///                 below 1 thin structures alias. Opacity is corrected so the image
///                 converges as the rate grows.
///   ertThreshold  accumulated opacity at which a ray stops (0.5..1, default 0.99; 1 never
///                 stops early, exact but slower).
///   background    straight RGBA color behind the volume.
///   camera        the view; link it with EntryExitPoints' camera (used for depth).
class Raycaster : public Processor {
    LUCENT_PROCESSOR(Raycaster, "Raycaster", "Rendering",
                     "Front-to-back direct volume rendering with opacity correction")
public:
    Raycaster();
    void initialize(ProcessContext& ctx) override;
    void process(ProcessContext& ctx) override;

    Inport<Volume> volume{"volume", "the volume to render"};
    Inport<RenderTarget> entry{"entry", "entry points"};
    Inport<RenderTarget> exit{"exit", "exit points"};
    Inport<TransferFunction> tf{"tf", "transfer function"};
    Outport<RenderTarget> image{"image", "rendered image"};

    FloatProperty samplingRate;
    FloatProperty ertThreshold;
    ColorProperty background;
    CameraProperty camera;

private:
    std::unique_ptr<VertexArray> empty_;
    std::shared_ptr<RenderTarget> target_;
};

}  // namespace lucent
