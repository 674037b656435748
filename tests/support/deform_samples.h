#pragma once
// Small skinned and morphed documents and scenes for the skin and morph tests: glTF built in
// code (GltfBuilder) for the import and render tests, and a larger Scene built directly for
// the GPU-against-CPU comparison.

#include "render/scene/scene.h"
#include "tests/support/gltf_samples.h"

#include <string>

namespace cliphud::test {

// A 2 x 0.5 m quad (x in [-1, 1], y in [-0.25, 0.25], z = 0, facing +z), emissive green so its
// coverage shows against the sky, every vertex weighted fully to joint 1 of a two-joint skin:
// "root" at the origin and its child "arm" at (0.5, 0, 0), rotated `degrees` about +z. The
// inverse bind matrices are those of the unrotated pose, so at 0 degrees the quad stays where
// it was modelled. The mesh node is placed at (5, 0, 0), which skinning must ignore.
GltfBuilder skinnedQuad(float degrees);

// The same quad, unskinned, with one morph target moving every vertex by (1, 0, 0): the mesh's
// default weight is 0, the node's `nodeWeight` (which overrides it).
GltfBuilder morphedQuad(float nodeWeight);

// The emissive green material the quads use (index into the builder's materials).
int addGreenMaterial(GltfBuilder& b);

// Imports a builder's document as "deform.gltf".
Scene importBuilder(const GltfBuilder& b);

// The import's error message, where the document must fail to import (a test failure if not).
std::string importError(const GltfBuilder& b);

// Expects a one-line message that starts with "deform.gltf: " and holds `mentions`.
void expectOneLine(const std::string& message, const std::string& mentions);

// The first mesh's first primitive, in the builder's JSON.
nlohmann::json& primitiveOf(GltfBuilder& b);

// A strip of `joints` joints in a chain (each 0.1 m along x from its parent, turned a little
// about z), and a mesh of two vertices per joint weighted to it and its neighbours through two
// sets of joints and weights, with `targets` morph targets moving position, normal and tangent,
// on a node that has its own transform (which skinning ignores). Weights of every third target
// are nonzero.
Scene skinnedStrip(int joints, int targets);

} // namespace cliphud::test
