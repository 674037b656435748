// The material texture slots of the forward pass, as render/passes/forward_pass.cpp binds them
// and forward.frag samples them: slot N is texture unit N and element N of uTextures; and the
// instance buffer's binding.
// Only #define lines and comments, so it is valid C, C++ and GLSL alike.
#ifndef CLIPHUD_FORWARD_INTERFACE_H
#define CLIPHUD_FORWARD_INTERFACE_H

#define FORWARD_SLOT_BASE_COLOUR 0 // sRGB
#define FORWARD_SLOT_METALLIC_ROUGHNESS 1
#define FORWARD_SLOT_NORMAL 2
#define FORWARD_SLOT_OCCLUSION 3
#define FORWARD_SLOT_EMISSIVE 4 // sRGB
// The material extensions' (material_lobes.glsl); bound only for a material that has them.
#define FORWARD_SLOT_CLEARCOAT 5           // R
#define FORWARD_SLOT_CLEARCOAT_ROUGHNESS 6 // G
#define FORWARD_SLOT_CLEARCOAT_NORMAL 7
#define FORWARD_SLOT_SPECULAR 8 // A
// sRGB: KHR_materials_specular's colour, or KHR_materials_pbrSpecularGlossiness's
// specularGlossinessTexture (sRGB specular in RGB, linear glossiness in A: an sRGB texture
// leaves alpha linear).
#define FORWARD_SLOT_SPECULAR_COLOUR 9
#define FORWARD_SLOT_SHEEN_COLOUR 10    // sRGB
#define FORWARD_SLOT_SHEEN_ROUGHNESS 11 // A
#define FORWARD_FIRST_EXTENSION_SLOT 5
// KHR_materials_transmission's factor (R) and KHR_materials_volume's thickness (G).
#define FORWARD_SLOT_TRANSMISSION 12
#define FORWARD_SLOT_THICKNESS 13
#define FORWARD_SLOTS 14

// The transmission stage's copy of the opaque scene colour (mipmapped), on the unit after the
// slots.
#define FORWARD_UNIT_SCENE_COLOUR FORWARD_SLOTS

// Storage buffer binding of the EXT_mesh_gpu_instancing instances (GpuInstance, gpu_scene.h)
// that forward.vert reads at uFirstInstance + gl_InstanceID.
#define FORWARD_INSTANCES 0
// Storage buffer binding of the punctual lights (PunctualLight, shaders/punctual_lights.glsl).
#define FORWARD_LIGHTS 1
// Storage buffer binding of the shadow records (ShadowRecord, shaders/shadows.glsl), and the
// texture units of the shadow maps: the cascade array (sampler2DArrayShadow) and the spot-light
// atlas (sampler2DShadow). GL guarantees only 16 fragment units; the forward pass checks that
// the device has FORWARD_UNITS_NEEDED (llvmpipe and NVIDIA have 32).
#define FORWARD_SHADOWS 4
#define FORWARD_UNIT_SHADOW_CASCADES 20
#define FORWARD_UNIT_SHADOW_ATLAS 21
#define FORWARD_UNITS_NEEDED 22

// deferred-lighting (deferred_lighting.comp): what it reads, below the shadow units; the colour
// it adds to is image unit 0.
#define DEFERRED_IN_DEPTH 0  // surface depth: the view depth
#define DEFERRED_IN_NORMAL 1 // normal+roughness: the shading normal
#define DEFERRED_IN_BASE 2   // surface base: base colour, metallic
#define DEFERRED_IN_SHAPE 3  // surface shape: geometric normal, roughness (0: lit), F0
#define DEFERRED_IN_UNITS 4
#define DEFERRED_OUT_COLOUR 0

#endif
