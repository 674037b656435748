#include "render/frame_plan.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace cliphud {

bool materialReflects(const Material& m, float roughnessCutoff) {
    if (m.reflective) {
        return *m.reflective;
    }
    return m.alphaMode != AlphaMode::Blend && m.roughness < roughnessCutoff;
}

std::string FramePlan::reason(const std::string& pass) const {
    for (const PassDecision& d : decisions) {
        if (d.pass == pass) {
            return d.why;
        }
    }
    return {};
}

FramePlan planFrame(const Scene& scene, const Settings& settings,
                    const std::vector<int>* visibleMaterials, std::size_t trackedObjects,
                    int deviceMaxSamples) {
    FramePlan plan;
    const int asked = settings.getInt("render.msaa");
    plan.samples = std::max(1, std::min(asked, deviceMaxSamples));
    plan.decisions.push_back({"forward", true, "draws the scene into HDR colour and depth"});
    if (plan.samples > 1) {
        std::string lowered = plan.samples < asked ? " (render.msaa=" + std::to_string(asked) +
                                                         " asked; this GPU allows " +
                                                         std::to_string(plan.samples) + ")"
                                                   : "";
        plan.decisions.push_back({"msaa-resolve", true,
                                  std::to_string(plan.samples) + "x MSAA" + lowered +
                                      ": colour averaged, depth and normals from the closest "
                                      "sample"});
    } else {
        plan.decisions.push_back({"msaa-resolve", false, "render.msaa=1"});
    }

    std::set<int> used;
    if (visibleMaterials) {
        used.insert(visibleMaterials->begin(), visibleMaterials->end());
    } else {
        for (const Node& n : scene.nodes) {
            if (n.mesh >= 0) {
                for (const Primitive& p : scene.meshes[std::size_t(n.mesh)].primitives) {
                    used.insert(p.material);
                }
            }
        }
    }
    const float cutoff = settings.getFloat("ssr.roughnessCutoff");
    std::string reflective;
    int reflectiveCount = 0;
    for (int index : used) {
        if (index < 0 || std::size_t(index) >= scene.materials.size()) {
            continue; // the default material is fully rough
        }
        const Material& m = scene.materials[std::size_t(index)];
        if (materialReflects(m, cutoff)) {
            ++reflectiveCount;
            if (reflectiveCount <= 3) {
                char buf[160];
                std::snprintf(
                    buf, sizeof buf, "%s'%s' (%s)", reflective.empty() ? "" : ", ", m.name.c_str(),
                    m.reflective
                        ? "marked reflective in extras"
                        : ("roughness " + std::to_string(m.roughness).substr(0, 4)).c_str());
                reflective += buf;
            }
        }
    }
    const char* where = visibleMaterials ? "visible" : "used";
    if (!settings.getBool("ssr.enabled")) {
        plan.decisions.push_back({"ssr", false, "ssr.enabled=false"});
    } else if (reflectiveCount == 0) {
        plan.decisions.push_back({"ssr", false,
                                  std::string("no ") + where +
                                      " material is reflective (roughness under "
                                      "ssr.roughnessCutoff=" +
                                      settings.text("ssr.roughnessCutoff") +
                                      " or marked in extras)"});
    } else {
        plan.ssr = true;
        plan.decisions.push_back({"ssr", true,
                                  std::to_string(reflectiveCount) + " " + where +
                                      " reflective material" + (reflectiveCount > 1 ? "s" : "") +
                                      ": " + reflective + (reflectiveCount > 3 ? ", ..." : "")});
    }
    plan.decisions.push_back({"tonemap", true, "HDR to display colours (ACES fit, sRGB)"});
    plan.decisions.push_back({"present", true, "copies the frame into the output"});
    if (!settings.getBool("overlay.enabled")) {
        plan.decisions.push_back({"overlay-occlusion", false, "overlay.enabled=false"});
        plan.decisions.push_back({"overlay", false, "overlay.enabled=false"});
    } else if (trackedObjects == 0) {
        plan.decisions.push_back({"overlay-occlusion", false, "no tracked objects"});
        plan.decisions.push_back({"overlay", false, "no tracked objects"});
    } else {
        plan.overlayOcclusion = settings.getChoice("overlay.occlusion") != "show";
        plan.decisions.push_back(
            {"overlay-occlusion", plan.overlayOcclusion,
             plan.overlayOcclusion
                 ? "overlay.occlusion=" + settings.getChoice("overlay.occlusion") +
                       ": markers hidden by scene geometry are " +
                       (settings.getChoice("overlay.occlusion") == "hide" ? "hidden" : "dimmed")
                 : std::string("overlay.occlusion=show")});
        plan.overlay = true;
        plan.decisions.push_back(
            {"overlay", true,
             std::to_string(trackedObjects) + " tracked object" + (trackedObjects > 1 ? "s" : "")});
    }
    return plan;
}

} // namespace cliphud
