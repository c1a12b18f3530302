#pragma once
// Conventions shared by every renderer, GPU and CPU reference alike.
#include <glm/glm.hpp>

namespace lucent {

class Volume;
struct Camera;

/// The matrices of one view of a volume: near and far planes fitted to its bounding sphere.
struct ViewFrame {
    glm::mat4 textureToWorld{1.0f};
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec2 clip{0.1f, 10.0f};
    glm::mat4 textureToClip() const { return projection * view * textureToWorld; }
};
ViewFrame viewFrame(const Camera& camera, const Volume& volume, glm::ivec2 imageSize);

/// World space: the volume's physical box (dims * spacing) centred at the origin and scaled
/// so its largest side is 2 units, then the volume's own world transform. Cameras and lights
/// in network files therefore work across volumes of any size.
glm::mat4 volumeTextureToWorld(const Volume& v);

/// Scale and offset (s, o) such that the transfer-function coordinate of a sampled texture
/// value t (as GL returns it for the volume's texture format) is t * s + o, mapping the
/// volume's dataRange() to [0,1].
glm::vec2 volumeTextureToTF(const Volume& v);

/// Converts a stored voxel value (as Volume::voxel returns it) to the transfer-function
/// coordinate, the same mapping as volumeTextureToTF applies on the GPU.
double volumeValueToTF(const Volume& v, double value);

}  // namespace lucent
