// What the SSR passes' C++ (render/passes/ssr_*.cpp) and GLSL (ssr_trace.glsl,
// ssr_composite.comp) must agree on: the march a METHOD define selects, the views of uView, and
// every texture unit and image unit they bind. Included by both: the C++ enums take their values
// from here, and the GLSL includes it through the shader loader (render/gl/program.cpp).
// Only #define lines and comments, so it is valid C, C++ and GLSL alike.
#ifndef CLIPHUD_SSR_INTERFACE_H
#define CLIPHUD_SSR_INTERFACE_H

// ssr.method: the value of the METHOD define (planar runs no trace).
#define SSR_METHOD_LINEAR 1
#define SSR_METHOD_REFINE 2
#define SSR_METHOD_DDA 3
#define SSR_METHOD_HIZ 4
#define SSR_METHOD_PLANAR 5

// ssr.debug: the value of uView in ssr_composite.comp.
#define SSR_VIEW_NONE 0
#define SSR_VIEW_REFLECTION 1
#define SSR_VIEW_CONFIDENCE 2
#define SSR_VIEW_STEPS 3
#define SSR_VIEW_DIFFERENCE 4

// ssr-trace and ssr-resolve (ssr_trace.glsl): texture units.
#define SSR_TRACE_COLOUR 0           // what reflections show
#define SSR_TRACE_DEPTH 1            // window depth the rays march against
#define SSR_TRACE_NORMAL_ROUGHNESS 2 // oct normal, roughness (2: none), weight
#define SSR_TRACE_ORIGIN_DEPTH 3     // this frame's depth (ray origins)
#define SSR_TRACE_HIZ 4              // closest depth, all mips (hiz only)
#define SSR_TRACE_HITS 5             // resolve: the half-resolution hits
#define SSR_TRACE_TRACE_STEPS 6      // resolve: the half-resolution trace's steps
#define SSR_TRACE_BASE 7             // resolve with COMPOSITE: this frame's lit colour
#define SSR_TRACE_SPECULAR_CHROMA 8  // resolve with COMPOSITE: the weight over its largest
#define SSR_TRACE_UNITS 9            // units above are unbound after the pass
// ... and image units.
// Colour and confidence, or (HITS) hit uv and confidence, or (COMPOSITE) the lit colour with
// reflections.
#define SSR_TRACE_OUT_REFLECTION 0
#define SSR_TRACE_OUT_STEPS 1 // DEBUG_STEPS: steps taken / maxSteps

// ssr-composite (ssr_composite.comp): texture units.
#define SSR_COMPOSITE_COLOUR 0
#define SSR_COMPOSITE_REFLECTION 1       // rgb colour, a confidence
#define SSR_COMPOSITE_NORMAL_ROUGHNESS 2 // oct normal, roughness, weight's largest component
#define SSR_COMPOSITE_DEPTH 3
#define SSR_COMPOSITE_PLANAR 4          // planar: mirrored scene colour
#define SSR_COMPOSITE_STEPS 5           // debug: steps / maxSteps
#define SSR_COMPOSITE_SPECULAR_CHROMA 6 // the weight over its largest component
#define SSR_COMPOSITE_UNITS 7
// ... and its image unit.
#define SSR_COMPOSITE_OUT_COLOUR 0

#endif
