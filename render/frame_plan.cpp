#include "render/frame_plan.h"

#include "render/scene/deformation.h"
#include "render/settings.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace cliphud {
namespace {

// The material indices a frame draws: the visible ones, or every one some node uses.
std::set<int> usedMaterials(const Scene& scene, const std::vector<int>* visible) {
    std::set<int> used;
    if (visible) {
        used.insert(visible->begin(), visible->end());
        return used;
    }
    for (const Node& n : scene.nodes) {
        if (n.mesh >= 0) {
            for (const Primitive& p : scene.meshes[std::size_t(n.mesh)].primitives) {
                used.insert(p.material);
            }
        }
    }
    return used;
}

// The visible (or used) reflective materials, named for the reason line: "'road' (roughness
// 0.05), ..." with at most three names.
struct Reflective {
    int count = 0;
    std::string names;
};

Reflective reflectiveMaterials(const Scene& scene, const std::vector<int>* visible, float cutoff) {
    Reflective r;
    for (int index : usedMaterials(scene, visible)) {
        if (index < 0 || std::size_t(index) >= scene.materials.size()) {
            continue; // the default material is fully rough
        }
        const Material& m = scene.materials[std::size_t(index)];
        if (!materialReflects(m, cutoff)) {
            continue;
        }
        if (++r.count <= 3) {
            char buf[160];
            std::snprintf(
                buf, sizeof buf, "%s'%s' (%s)", r.names.empty() ? "" : ", ", m.name.c_str(),
                m.reflective ? "marked reflective in extras"
                             : ("roughness " + std::to_string(m.roughness).substr(0, 4)).c_str());
            r.names += buf;
        }
    }
    return r;
}

// The transmissive materials among them, named for the reason line as the reflective ones are.
Reflective transmissiveMaterials(const Scene& scene, const std::vector<int>* visible) {
    Reflective r;
    for (int index : usedMaterials(scene, visible)) {
        if (index < 0 || std::size_t(index) >= scene.materials.size() ||
            !scene.materials[std::size_t(index)].transmission.transmits()) {
            continue; // the default material is opaque
        }
        const Material& m = scene.materials[std::size_t(index)];
        if (++r.count <= 3) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "%s'%s' (transmission %.2f, ",
                          r.names.empty() ? "" : ", ", m.name.c_str(),
                          double(m.transmission.factor));
            r.names += buf +
                       (m.transmission.thickness > 0.0f
                            ? "thickness " + formatSettingNumber(double(m.transmission.thickness))
                            : std::string("thin-walled")) +
                       ")";
        }
    }
    return r;
}

// How many of the visible (or used) materials blend (alpha mode BLEND).
int blendedMaterials(const Scene& scene, const std::vector<int>* visible) {
    int count = 0;
    for (int index : usedMaterials(scene, visible)) {
        count += index >= 0 && std::size_t(index) < scene.materials.size() &&
                         scene.materials[std::size_t(index)].alphaMode == AlphaMode::Blend
                     ? 1
                     : 0;
    }
    return count;
}

class PlanBuilder {
public:
    explicit PlanBuilder(FramePlan& plan) : mPlan(plan) {}
    bool add(const char* pass, bool runs, std::string why) {
        mPlan.decisions.push_back({pass, runs, std::move(why)});
        return runs;
    }

private:
    FramePlan& mPlan;
};

} // namespace

bool materialReflects(const Material& m, float roughnessCutoff) {
    if (m.transmission.transmits()) {
        return false;
    }
    if (m.unlit) {
        return false; // KHR_materials_unlit: light, reflected or not, does not reach it
    }
    if (m.reflective) {
        return *m.reflective;
    }
    return m.alphaMode != AlphaMode::Blend && m.roughness < roughnessCutoff;
}

LightCounts countLights(const Scene& scene) {
    LightCounts c;
    for (const Light& l : scene.lights) {
        if (l.node < 0 || std::size_t(l.node) >= scene.nodes.size()) {
            ++c.unplaced;
        } else if (l.type == Light::Type::Directional) {
            ++c.directional;
        } else if (l.type == Light::Type::Point) {
            ++c.point;
        } else {
            ++c.spot;
        }
    }
    return c;
}

bool FramePlan::runs(const std::string& pass) const {
    for (const PassDecision& d : decisions) {
        if (d.pass == pass) {
            return d.runs;
        }
    }
    return false;
}

std::string FramePlan::reason(const std::string& pass) const {
    for (const PassDecision& d : decisions) {
        if (d.pass == pass) {
            return d.why;
        }
    }
    return {};
}

FramePlan planFrame(const Scene& scene, const Options& options, const std::vector<int>* visible,
                    std::size_t trackedObjects) {
    PlanView view;
    view.visibleMaterials = visible;
    view.trackedObjects = trackedObjects;
    return planFrame(scene, options, view);
}

FramePlan planFrame(const Scene& scene, const Options& options, const PlanView& view) {
    FramePlan plan;
    PlanBuilder add(plan);
    const int asked = options.render.msaa;
    plan.samples = std::max(1, std::min(asked, view.deviceMaxSamples));
    const DeformCounts deformed = countDeformed(scene);
    if (deformed.primitives() == 0) {
        add.add("deform", false, "no skins or morph targets");
    } else {
        auto counted = [](std::size_t n, const char* what) {
            return std::to_string(n) + " " + what + " primitive" + (n == 1 ? "" : "s");
        };
        std::string what = deformed.skinned > 0 ? counted(deformed.skinned, "skinned") : "";
        if (deformed.morphed > 0) {
            what += (what.empty() ? "" : ", ") + counted(deformed.morphed, "morphed");
        }
        add.add("deform", true,
                what + " (" + std::to_string(deformed.vertices) +
                    " vertices): moved once for every pass that draws them");
    }
    plan.environment = environmentRequest(options.env, scene, view.environmentFile);
    const EnvironmentRequest& env = plan.environment;
    if (!env.present()) {
        add.add("env-prefilter", false,
                env.noneReason + ": no environment (ambient is zero; only the scene's lights)");
    } else if (view.environmentHeld && view.environmentHeld->sameAs(env)) {
        add.add("env-prefilter", false, "environment " + env.name() + " unchanged");
    } else {
        add.add("env-prefilter", true,
                "environment " + env.name() + " changed: " + describePrefilter(env.knobs) +
                    " (once)");
    }
    const ShadowSelection chosen =
        view.shadows ? ShadowSelection() : chooseShadowCasters(scene, options.shadows);
    const ShadowSelection& shadows = view.shadows ? *view.shadows : chosen;
    const ShadowPassReason cascades = cascadesReason(shadows, options.shadows);
    add.add("shadow-cascades", cascades.runs, cascades.why);
    const ShadowPassReason spots = spotsReason(shadows, options.shadows);
    add.add("shadow-spots", spots.runs, spots.why);
    const LightCounts lights = countLights(scene);
    const int threshold = options.lights.clusterThreshold;
    const std::string culledLights =
        std::to_string(lights.culled()) + " point/spot light" + (lights.culled() == 1 ? "" : "s");
    plan.lightCulling = lights.culled() >= threshold;
    add.add("light-cull", plan.lightCulling,
            plan.lightCulling
                ? culledLights + " (lights.clusterThreshold=" + std::to_string(threshold) +
                      "): sorted into clusters of the view, each pixel shades only its "
                      "cluster's and the directional ones"
                : culledLights + ", under lights.clusterThreshold=" + std::to_string(threshold) +
                      ": every pixel loops over all lights");
    add.add("forward", true, "draws the scene into HDR colour and depth");
    const Reflective glass = transmissiveMaterials(scene, view.visibleMaterials);
    plan.transmission = glass.count > 0;
    const bool deferredAsked = options.render.shading == Shading::Deferred;
    plan.deferredLighting = deferredAsked && plan.samples == 1;
    add.add("deferred-lighting", plan.deferredLighting,
            !deferredAsked ? "render.shading=forward: the forward pass shades every light"
            : !plan.deferredLighting
                ? std::to_string(plan.samples) +
                      "x MSAA: deferred shading is for single-sample frames; shaded forward"
                : "render.shading=deferred: " +
                      (scene.lights.empty() ? std::string("the built-in sun")
                                            : std::to_string(scene.lights.size()) + " light" +
                                                  (scene.lights.size() == 1 ? "" : "s")) +
                      " on the opaque base-lobe pixels, in a compute pass over their surface "
                      "data; layered, glass and blended materials are shaded forward");
    const int blended = blendedMaterials(scene, view.visibleMaterials);
    const bool blendLater = plan.deferredLighting && !plan.transmission && blended > 0;
    add.add("forward-blend", blendLater,
            blendLater ? std::to_string(blended) + " blended material" + (blended == 1 ? "" : "s") +
                             ": drawn over the opaque pixels once deferred-lighting has lit them"
            : !plan.deferredLighting ? "the forward pass draws the blended materials itself"
            : plan.transmission
                ? "the transmission pass draws the blended materials"
                : std::string("no ") + (view.visibleMaterials ? "visible" : "used") +
                      " material is blended");
    if (glass.count == 0) {
        const std::string none = std::string("no ") + (view.visibleMaterials ? "visible" : "used") +
                                 " material is transmissive";
        add.add("transmission-copy", false, none);
        add.add("transmission", false, none);
    } else {
        const std::string which = std::to_string(glass.count) + " " +
                                  (view.visibleMaterials ? "visible" : "used") +
                                  " transmissive material" + (glass.count > 1 ? "s" : "") + ": " +
                                  glass.names + (glass.count > 3 ? ", ..." : "");
        add.add("transmission-copy", true,
                which + "; the opaque scene's colour copied with mips for them to refract");
        add.add("transmission", true, which + "; drawn over the copy, then the blended draws");
    }
    if (plan.samples > 1) {
        std::string lowered = plan.samples < asked ? " (render.msaa=" + std::to_string(asked) +
                                                         " asked; this GPU allows " +
                                                         std::to_string(plan.samples) + ")"
                                                   : "";
        add.add("msaa-resolve", true,
                std::to_string(plan.samples) + "x MSAA" + lowered +
                    ": colour averaged, depth and normals from the closest sample");
    } else {
        add.add("msaa-resolve", false, "render.msaa=1");
    }

    // SSR: the composite runs when the scene calls for reflections; the method, resolution,
    // source and debug view choose what feeds it.
    const SsrOptions& ssr = options.ssr;
    const Reflective reflective =
        reflectiveMaterials(scene, view.visibleMaterials, ssr.roughnessCutoff);
    const char* where = view.visibleMaterials ? "visible" : "used";
    std::string noSsr;
    if (!ssr.enabled) {
        noSsr = "ssr.enabled=false";
    } else if (reflective.count == 0) {
        noSsr = std::string("no ") + where +
                " material is reflective (roughness under ssr.roughnessCutoff=" +
                formatSettingNumber(double(ssr.roughnessCutoff)) + " or marked in extras)";
    }
    plan.ssr = noSsr.empty();
    const bool marching = ssr.method != SsrMethod::Planar;
    const bool difference = ssr.debug == SsrDebug::Difference;
    const std::string method = std::string("ssr.method=") + settingWord(ssr.method);
    const bool planar = plan.ssr && (!marching || difference);
    add.add("light-cull-planar", planar && plan.lightCulling,
            !planar             ? "forward-planar does not run"
            : plan.lightCulling ? "forward-planar runs: the mirrored view's own clusters"
                                : "light-cull does not run: forward-planar loops over all lights");
    if (!plan.ssr) {
        add.add("forward-planar", false, noSsr);
    } else if (!marching) {
        add.add("forward-planar", true,
                method + ": the scene mirrored about the road plane, the "
                         "exact reflection");
    } else {
        add.add("forward-planar", difference,
                difference ? "ssr.debug=difference: the exact reference "
                             "beside the trace"
                           : method + " marches the depth buffer");
    }
    const std::string marchReason = !plan.ssr ? noSsr : !marching ? method + " traces no rays" : "";
    add.add("hiz-build", marchReason.empty() && ssr.method == SsrMethod::HiZ,
            !marchReason.empty()           ? marchReason
            : ssr.method == SsrMethod::HiZ ? method + ": closest-depth pyramid"
                                           : method + " needs no depth pyramid");
    add.add("ssr-trace", marchReason.empty(),
            !marchReason.empty()
                ? marchReason
                : method + (ssr.resolution == SsrResolution::Half ? ": one ray per 2x2 pixels"
                                                                  : ": one ray per pixel"));
    const bool half = ssr.resolution == SsrResolution::Half;
    // A debug view shows the reflection or its steps apart from the colour: only then is the
    // full-resolution reflection a target of its own.
    plan.resolveInComposite = marchReason.empty() && half && ssr.debug == SsrDebug::None;
    add.add("ssr-resolve", marchReason.empty() && half && !plan.resolveInComposite,
            !marchReason.empty()      ? marchReason
            : !half                   ? "ssr.resolution=full"
            : plan.resolveInComposite ? "ssr-composite resolves each pixel's hit itself (no "
                                        "ssr.debug view needs the reflection apart)"
                                      : "ssr.resolution=half: each pixel's hit from its "
                                        "neighbours', kept for ssr.debug=" +
                                            std::string(settingWord(ssr.debug)));
    add.add("ssr-composite", plan.ssr,
            plan.ssr ? std::to_string(reflective.count) + " " + where + " reflective material" +
                           (reflective.count > 1 ? "s" : "") + ": " + reflective.names +
                           (reflective.count > 3 ? ", ..." : "") +
                           (plan.resolveInComposite
                                ? std::string("; each pixel's hit resolved from the "
                                              "half-resolution trace's in the same pass")
                                : std::string()) +
                           (ssr.debug != SsrDebug::None
                                ? std::string("; shows ssr.debug=") + settingWord(ssr.debug)
                                : std::string())
                     : noSsr);
    const bool previous = ssr.source == SsrSource::Previous;
    add.add("ssr-history", plan.ssr && previous,
            !plan.ssr  ? noSsr
            : previous ? "ssr.source=previous: keeps this frame for the next"
                       : "ssr.source=current");

    const BloomOptions& bloom = options.bloom;
    const std::string bloomHow = "threshold " + formatSettingNumber(double(bloom.threshold)) +
                                 ", intensity " + formatSettingNumber(double(bloom.intensity)) +
                                 ", " + std::to_string(bloom.mips) + " half-resolution mips";
    if (bloom.enabled == BloomMode::Off) {
        add.add("bloom", false, "bloom.enabled=off");
    } else if (bloom.enabled == BloomMode::On) {
        add.add("bloom", true, "bloom.enabled=on: " + bloomHow);
    } else if (scene.bloom) {
        add.add("bloom", true, "the scene asks for it (extras cliphud.bloom): " + bloomHow);
    } else {
        add.add("bloom", false,
                "bloom.enabled=auto and the scene does not ask for it in its extras");
    }
    add.add("tonemap", true, "HDR to display colours (ACES fit, sRGB)");
    add.add("present", true, "copies the frame into the output");

    const OverlayOptions& hud = options.overlay;
    if (!hud.enabled) {
        add.add("overlay-occlusion", false, "overlay.enabled=false");
        add.add("overlay", false, "overlay.enabled=false");
    } else if (view.trackedObjects == 0) {
        add.add("overlay-occlusion", false, "no tracked objects");
        add.add("overlay", false, "no tracked objects");
    } else {
        if (hud.occlusion == OcclusionMode::Show) {
            add.add("overlay-occlusion", false, "overlay.occlusion=show");
        } else if (view.occlusionProbes == 0) {
            add.add("overlay-occlusion", false, "no marker is on screen");
        } else {
            const bool hide = hud.occlusion == OcclusionMode::Hide;
            add.add("overlay-occlusion", true,
                    std::string("overlay.occlusion=") + (hide ? "hide" : "dim") +
                        ": markers hidden by scene geometry are " + (hide ? "hidden" : "dimmed"));
        }
        add.add("overlay", true,
                std::to_string(view.trackedObjects) + " tracked object" +
                    (view.trackedObjects > 1 ? "s" : ""));
    }
    return plan;
}

} // namespace cliphud
