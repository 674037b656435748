// What the image-based lighting's C++ (render/environment/) and GLSL (environment.glsl, sky.frag,
// ibl_*.comp) must agree on: the texture units the prefiltered environment is bound to in every
// shader that reads it, the irradiance modes of uEnvIrradiance, the background modes of sky.frag
// and the prefilter shaders' units. Included by both.
// Only #define lines and comments, so it is valid C, C++ and GLSL alike.
#ifndef CLIPHUD_ENVIRONMENT_INTERFACE_H
#define CLIPHUD_ENVIRONMENT_INTERFACE_H

// Units of the lookups (environment.glsl): high, so they stay clear of the forward pass's
// material slots (forward_interface.h) and the screen passes' units, which count up from 0.
// A sampler type per unit: GL refuses a draw with a 2D and a cube sampler on one unit.
#define ENV_UNIT_SOURCE 15         // the environment cubemap, all mips (background: mip 0)
#define ENV_UNIT_RADIANCE 16       // GGX-prefiltered radiance, roughness = lod / (mips - 1)
#define ENV_UNIT_IRRADIANCE_SH 17  // env.irradiance=sh: a 9x1 texture of coefficients
#define ENV_UNIT_IRRADIANCE_MAP 18 // env.irradiance=map: a small cubemap
#define ENV_UNIT_BRDF_LUT 19       // split-sum scale and bias (rg), by (nDotV, roughness)

// uEnvIrradiance: which irradiance the environment has (NONE: no environment at all).
#define ENV_IRRADIANCE_NONE 0
#define ENV_IRRADIANCE_SH 1
#define ENV_IRRADIANCE_MAP 2

// sky.frag's uBackground.
#define ENV_BACKGROUND_SKY 1  // the procedural sky with its sun disc
#define ENV_BACKGROUND_CUBE 2 // the environment cubemap, mip 0

// The prefilter compute shaders (ibl_*.comp): the texture they read and the image they write.
#define IBL_IN 0
#define IBL_OUT 0

#endif
