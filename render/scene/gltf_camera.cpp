#include "render/scene/gltf_camera.h"

#include <cmath>
#include <limits>

namespace cliphud::gltf {
CameraInfo importCamera(const ImportContext& ctx, const tinygltf::Camera& c, std::size_t index) {
    std::string where = describe("camera", index, c.name);
    CameraInfo cam;
    cam.name = c.name;
    if (c.type == "perspective") {
        const tinygltf::PerspectiveCamera& p = c.perspective;
        if (!finiteFloat(p.yfov) || !(p.yfov > 0.0 && p.yfov < kPi)) {
            ctx.fail(where + " has yfov " + std::to_string(p.yfov) + "; it must be in (0, pi)");
        }
        if (!finiteFloat(p.znear) || !(p.znear > 0.0)) {
            ctx.fail(where + " has znear " + std::to_string(p.znear) + "; it must be above 0");
        }
        if (!finiteFloat(p.zfar) || (p.zfar != 0.0 && !(p.zfar > p.znear))) {
            ctx.fail(where + " has zfar " + std::to_string(p.zfar) +
                     "; it must be above znear, or absent for an infinite far plane");
        }
        if (!finiteFloat(p.aspectRatio) || p.aspectRatio < 0.0) {
            ctx.fail(where + " has an aspectRatio that is not a finite number > 0");
        }
        cam.perspective = true;
        cam.yfov = float(p.yfov);
        cam.aspectRatio = float(p.aspectRatio);
        cam.zNear = float(p.znear);
        cam.zFar = float(p.zfar);
    } else if (c.type == "orthographic") {
        const tinygltf::OrthographicCamera& o = c.orthographic;
        if (!finiteFloat(o.xmag) || !finiteFloat(o.ymag) || o.xmag == 0.0 || o.ymag == 0.0) {
            ctx.fail(where + " has xmag " + std::to_string(o.xmag) + " and ymag " +
                     std::to_string(o.ymag) + "; both must be finite and non-zero");
        }
        if (!finiteFloat(o.znear) || !finiteFloat(o.zfar) || o.znear < 0.0 || !(o.zfar > o.znear)) {
            ctx.fail(where + " has znear " + std::to_string(o.znear) + " and zfar " +
                     std::to_string(o.zfar) + "; they must satisfy 0 <= znear < zfar");
        }
        cam.perspective = false;
        cam.xmag = float(o.xmag);
        cam.ymag = float(o.ymag);
        cam.zNear = float(o.znear);
        cam.zFar = float(o.zfar);
    } else {
        ctx.fail(where + " has type '" + c.type + "'; expected perspective or orthographic");
    }
    return cam;
}

} // namespace cliphud::gltf
