// The AnisotropicRaycaster: core's raycaster.frag (ray setup, midpoint sampling, opacity
// correction, front-to-back compositing, early termination, gradients from lib/gradients.glsl)
// with its Blinn-Phong call replaced by shadeAnisotropic (lib/kajiyakay.glsl), which blends
// Blinn-Phong with Kajiya-Kay strand lighting. Feature defines, set by the processor:
//   SHADING 1, GRADIENT_METHOD, GRADIENT_FROM_ALPHA   as for the Raycaster
//   FIBER_SOURCE                                      FIBER_AXIS | FIBER_GRADIENT_TANGENT
//
// The loop is reused, not copied: raycaster.frag's SHADE_FUNCTION extension point names the
// shading function its shade() calls, with shadeBlinnPhong's arguments (TF color, world
// gradient, |g| in voxel units, world position, light visibility). The shared library pieces are included first
// so shadeAnisotropic can use them; the ShaderManager includes each file once, so
// raycaster.frag's own includes of them add nothing.
#include "lib/sampling.glsl"
#include "lib/compositing.glsl"
// lib/rayview.glsl before lib/shading.glsl: the same per-ray view vector as the Raycaster.
#include "lib/rayview.glsl"
#include "lib/shading.glsl"
#include "lib/kajiyakay.glsl"

#define SHADE_FUNCTION shadeAnisotropic
#define SHADE_BEGIN beginAnisotropic
#include "raycaster.frag"
