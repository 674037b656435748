#version 450 core
// Forward pass: world-space position, normal, tangent frame, both uv sets and the vertex
// colour (COLOR_0; white without one) for lighting, per instance for an instanced node.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv0;
layout(location = 4) in vec2 aUv1;
layout(location = 5) in vec4 aColour;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProj;
uniform vec4 uClipPlane; // world-space plane; only used with GL_CLIP_DISTANCE0 enabled

#include "forward_interface.h"
// EXT_mesh_gpu_instancing: instance gl_InstanceID of this draw is element uFirstInstance +
// gl_InstanceID, placed at uModel * model. uFirstInstance < 0: not instanced (no buffer read,
// none need be bound).
struct Instance {
    mat4 model;
    mat4 normal; // cofactors of the model matrix, upper 3 x 3
};
layout(std430, binding = FORWARD_INSTANCES) readonly buffer Instances {
    Instance uInstances[];
};
uniform int uFirstInstance;

out vec3 vWorldPos;
out vec3 vNormal;
out vec4 vTangent;
out vec2 vUv0;
out vec2 vUv1;
out vec4 vColour;
// The model matrix's scale on each axis: KHR_materials_volume's thickness is in mesh units.
out vec3 vModelScale;

void main() {
    mat4 model = uModel;
    mat3 normalMatrix = uNormalMatrix;
    if (uFirstInstance >= 0) {
        Instance instance = uInstances[uFirstInstance + gl_InstanceID];
        model = uModel * instance.model;
        normalMatrix = uNormalMatrix * mat3(instance.normal);
    }
    vec4 world = model * vec4(aPosition, 1.0);
    vWorldPos = world.xyz;
    vNormal = normalMatrix * aNormal;
    vTangent = vec4(mat3(model) * aTangent.xyz, aTangent.w);
    vUv0 = aUv0;
    vUv1 = aUv1;
    vColour = aColour;
    vModelScale = vec3(length(model[0].xyz), length(model[1].xyz), length(model[2].xyz));
    gl_ClipDistance[0] = dot(vec4(world.xyz, 1.0), uClipPlane);
    gl_Position = uViewProj * world;
}
