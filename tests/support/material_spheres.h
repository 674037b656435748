#pragma once
// A unit sphere for material tests, in code (Scene) or as a glTF document (to go through the
// import), and its pictures: linear HDR as the forward pass wrote it, or the displayed 8-bit
// image, seen from (0, 0, 3) looking at the origin, square. spherePoint says where on the
// sphere a pixel looks, so tests can compare the centre (facing the eye) with the rim (grazing).

#include "render/image.h"
#include "render/scene/scene.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace cliphud::test {

// UV sphere of radius 1 at the origin: normals, TEXCOORD_0 (u round the equator, v pole to
// pole), no tangents; with `material`.
Scene sphereScene(const Material& material);

// The same sphere as a glTF document (one buffer in a data: URI) with material 0 `material`;
// `extensionsUsed` lists the material's extensions.
nlohmann::json sphereGltf(const nlohmann::json& material);

struct HdrImage {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels; // rows bottom to top, as OpenGL reads them
    const glm::vec4& at(int x, int y) const { return pixels[std::size_t(y * width + x)]; }
};

HdrImage renderHdr(Scene scene, int size);
Image renderDisplay(Scene scene, int size);

// Where the centre of pixel (x, y) (rows bottom to top) of a picture from renderHdr meets the
// ideal sphere: its normal and n.v; hit false where it misses.
struct SpherePoint {
    bool hit = false;
    glm::vec3 normal{0.0f};
    float nDotV = -1.0f;
};
SpherePoint spherePoint(const HdrImage& image, int x, int y);

} // namespace cliphud::test
