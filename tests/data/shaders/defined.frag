#version 450 core
// The written value depends on the injected defines.
#include "lib/value.glsl"
layout(location = 0) out vec4 fragColor;
void main() {
#ifdef MODE_DOUBLE
    fragColor = vec4(2.0 * featureValue(), 0.0, 0.0, 1.0);
#else
    fragColor = vec4(featureValue(), 0.0, 0.0, 1.0);
#endif
}
