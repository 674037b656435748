#pragma once
// How steady a reflection is over time: what `cliphud bench ssr` reports beside accuracy.
//
//  * stillFlicker: the camera and scene hold still for N frames; per masked pixel, the standard
//    deviation over the frames of each of R, G, B (colour in 0..1), the largest of the three;
//    the 99th percentile over the masked pixels. A renderer without temporal noise or feedback
//    scores exactly 0.
//  * reprojectedChange: the camera moves between two frames; each masked pixel of the later
//    frame is followed back to the earlier one through its own depth (the surface it shows is
//    static), and |later - earlier there| (bilinear, mean of R, G, B, 0..1) is taken where the
//    earlier frame shows the same surface (its depth there unprojects to within 2 cm + 0.2 % of
//    the distance from the earlier eye) and the pixel is masked in it too. A mirror's content moves
//    with the mirrored depth, not the surface's: even an exact reflection changes, so a method is
//    compared with the exact reference's own change.
//
// Contract: images are Image (top row first, 8-bit), masks one byte per pixel top row first,
// depth buffers as read back from GL (bottom row first, window depth 0..1, 4 floats a texel
// with depth in the first). viewProj matrices map world to clip for each frame's camera.

#include "app/bench/image_metrics.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace cliphud {

double stillFlicker(const std::vector<Image>& frames, const PixelMask& mask);

struct ReprojectedChange {
    double mean = 0.0;
    double p99 = 0.0;
    std::size_t pixels = 0; // masked pixels followed back to a matching one
};

struct ReprojectionFrame {
    const Image* image = nullptr;
    const std::vector<float>* depth = nullptr; // GL readback, 4 floats a texel
    const PixelMask* mask = nullptr;
    glm::mat4 viewProj{1.0f};
    glm::vec3 eye{0.0f}; // world position of the camera
};

ReprojectedChange reprojectedChange(const ReprojectionFrame& earlier,
                                    const ReprojectionFrame& later);

// The q-quantile (0..1) of values, nearest rank; 0 for none. Reorders values.
double quantile(std::vector<double>& values, double q);

} // namespace cliphud
