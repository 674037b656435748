#pragma once
// Tangents for glTF primitives that need them and have none (internal to render/scene).
//
// glTF 2.0: "When tangents are not specified, client implementations SHOULD calculate tangents
// using default MikkTSpace algorithms with the specified vertex positions, normals, and texture
// coordinates associated with the normal texture." So a triangle primitive without TANGENT
// whose material has a normal texture (or, without one, a KHR_materials_clearcoat normal
// texture) gets MikkTSpace tangents (render/scene/mikktspace.h) from that texture's uv set, taken
// through its KHR_texture_transform (the axes along which the map is sampled, so a rotated normal
// map is lit the right way round), and hasTangents. Every other primitive is left as it is, at no
// cost.
//
// The bitangent sign w is MikkTSpace's negated: glTF's v runs down the image and its normal
// maps' green up (the OpenGL convention, +Y up), so the bitangent cross(normal, tangent) * w
// must point along decreasing v. That is also what MikkTSpace gives on v-up uvs (1 - v), the
// ones Blender bakes and computes tangents with.
//
// Tangents are per vertex in Vertex, and MikkTSpace gives them per triangle corner: a vertex
// whose corners get different tangents (a mirrored uv seam, two fans meeting at one point) is
// copied to the end of the vertex list with the other tangent, and those corners' indices
// point at the copy. Copies repeat a vertex, so the bounds do not change; they are taken from
// the decode budget. A primitive without indices has one vertex per corner and is not split.

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace cliphud::gltf {

// Gives the triangles of `prim` MikkTSpace tangents from the uv set and transform of
// `normalTexture`, and sets hasTangents. Returns, for every vertex appended, the vertex it
// copies, so per-vertex data kept outside Vertex can be copied alike. `where` names the
// primitive in a budget error.
std::vector<std::uint32_t> generateTangents(ImportContext& ctx, Primitive& prim,
                                            const TextureRef& normalTexture,
                                            const std::string& where);

// Every triangle primitive of `meshes` without tangents whose material has a normal texture.
void generateMissingTangents(ImportContext& ctx, std::vector<Mesh>& meshes,
                             const std::vector<Material>& materials);

} // namespace cliphud::gltf
