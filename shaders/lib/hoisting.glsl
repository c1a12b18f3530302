// Uniforms read once per invocation instead of once per sample (docs/performance.md,
// "Uniforms in the loop"). llvmpipe (Mesa 22.3) compiles shaders without loop-invariant code
// motion, and a uniform read inside the sampling loop's divergent control flow costs about a
// gather per component at every sample: in a Phong frame, 2-3 % of the unshaded frame per
// component. A plain copy into a variable before the loop does not help: the compiler moves
// the load back to its uses. hoisted(x) is x times a 1 the compiler cannot prove, computed
// where it is written, so the product stays there; it is x exactly (x * 1 is x in IEEE
// arithmetic, infinities and NaN included).
//
// A shader calls beginHoisting(c) first, with a condition that is true at run time but not
// known to the compiler (fragment shaders: gl_FragCoord.x >= 0.0; compute shaders:
// gl_NumWorkGroups.x > 0u), then the begin functions of the libraries it uses
// (beginSampling, beginGradients, beginShading, ...). Until then a library's copies are 0,
// and a missing call renders wrongly: black or transparent where the sampling's copies are
// missing, ambient only without the gradients', unshadowed without the shadows', undefined
// without the color bleeding's or the empty space's. The reference tests of the core's
// shaders catch each of these.
#pragma once

float hoistingOne = 0.0;
int hoistingOneInt = 0;

void beginHoisting(bool alwaysTrue) {
    hoistingOne = alwaysTrue ? 1.0 : 0.0;
    hoistingOneInt = alwaysTrue ? 1 : 0;
}

float hoisted(float x) { return x * hoistingOne; }
vec2 hoisted(vec2 x) { return x * hoistingOne; }
vec3 hoisted(vec3 x) { return x * hoistingOne; }
vec4 hoisted(vec4 x) { return x * hoistingOne; }
mat3 hoisted(mat3 x) { return x * hoistingOne; }
mat4 hoisted(mat4 x) { return x * hoistingOne; }
int hoisted(int x) { return x * hoistingOneInt; }
ivec2 hoisted(ivec2 x) { return x * hoistingOneInt; }
ivec3 hoisted(ivec3 x) { return x * hoistingOneInt; }
