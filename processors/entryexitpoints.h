#pragma once
#include <memory>

#include "core/datatypes.h"
#include "core/gl/glbuffer.h"
#include "core/gl/glframebuffer.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

class Program;

/// Renders the volume's bounding box as seen by the camera: entry and exit texture
/// coordinates in render targets, alpha 1 where a ray exists, in one pass over the back faces
/// (the exits), each computing its pixel's entry along the ray (shaders/entryexit.frag).
/// Where the near plane cuts the box (camera inside the volume), entry points lie on the near
/// plane, so rays start at the camera.
/// Inport   volume: the volume whose box is the proxy geometry.
/// Outports entry, exit: RGBA16 (unsigned normalized, kFormat), rgb = texture coordinate in
///          [0, 1], a = 1 on valid rays; no depth textures.
/// Properties:
///   camera  the view (link it with the raycaster's camera).
class EntryExitPoints : public Processor {
    LUCENT_PROCESSOR(EntryExitPoints, "EntryExitPoints", "Rendering",
                     "Ray entry and exit points of the volume's box, near-plane clipped")
public:
    /// The entry and exit points' color format.
    static constexpr GLenum kFormat = GL_RGBA16;
    EntryExitPoints();
    void initialize(ProcessContext& ctx) override;
    void process(ProcessContext& ctx) override;

    Inport<Volume> volume{"volume", "volume whose bounding box is rendered"};
    Outport<RenderTarget> entry{"entry", "entry points (texture coordinates)"};
    Outport<RenderTarget> exit{"exit", "exit points (texture coordinates)"};
    CameraProperty camera;

private:
    std::unique_ptr<Framebuffer> both_;  // the exit and entry colors
    std::unique_ptr<VertexArray> cube_;
    std::unique_ptr<Buffer> vertices_;
    std::unique_ptr<Buffer> indices_;
    std::shared_ptr<RenderTarget> entryTarget_;
    std::shared_ptr<RenderTarget> exitTarget_;
};

}  // namespace lucent
