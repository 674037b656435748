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

// KHR_materials_transmission's factor (R) and KHR_materials_volume's thickness (G).
#define FORWARD_SLOT_TRANSMISSION 5
#define FORWARD_SLOT_THICKNESS 6
#define FORWARD_SLOTS 7

// The transmission stage's copy of the opaque scene colour (mipmapped), on the unit after the
// slots.
#define FORWARD_UNIT_SCENE_COLOUR FORWARD_SLOTS

// Storage buffer binding of the EXT_mesh_gpu_instancing instances (GpuInstance, gpu_scene.h)
// that forward.vert reads at uFirstInstance + gl_InstanceID.
#define FORWARD_INSTANCES 0

#endif
