// The view vector of the ray being cast, the same for all its samples, set once per ray by
// raycaster.frag's main (docs/shading-model.md): a perspective primary ray runs from the eye,
// an orthographic one along the view direction, and the ray tracer's secondary rays carry
// their own direction. Declares SHADE_VIEW_VECTOR for lib/shading.glsl, so include it before
// that file (raycaster.frag does; a shader that includes lib/shading.glsl itself before
// raycaster.frag, as the anisotropic plugin's, includes this first). Not with lighting =
// distant on primary rays (SHADE_DISTANT), whose viewer is at infinity anyway.
#pragma once

#ifndef RAY_TRACING
#define RAY_TRACING 0
#endif
#ifndef SHADING
#define SHADING 0
#endif

#if RAY_TRACING
#define SHADE_PER_RAY_VIEW 1
#elif SHADING && !defined(SHADE_VIEW_VECTOR)
#ifdef SHADE_DISTANT
#if !SHADE_DISTANT
#define SHADE_PER_RAY_VIEW 1
#endif
#else
#define SHADE_PER_RAY_VIEW 1
#endif
#endif

#ifdef SHADE_PER_RAY_VIEW
vec3 rayViewVector = vec3(0.0, 0.0, 1.0);
#define SHADE_VIEW_VECTOR rayViewVector
#endif
