#include "render/environment/environment_request.h"

#include <algorithm>

namespace cliphud {

PrefilterKnobs prefilterKnobs(const EnvironmentOptions& options) {
    PrefilterKnobs k;
    int size = 8;
    while (size < options.faceSize && size < 1024) {
        size *= 2;
    }
    k.faceSize = size;
    int mips = 1;
    while ((size >> mips) > 0) {
        ++mips;
    }
    k.mipCount = std::clamp(options.mipCount, 1, mips);
    k.specularSamples = std::clamp(options.specularSamples, 1, 4096);
    k.irradiance = options.irradiance;
    return k;
}

std::string describePrefilter(const PrefilterKnobs& k) {
    std::string irradiance = k.irradiance == IrradianceMethod::Sh
                                 ? "SH9 irradiance"
                                 : std::to_string(kIrradianceMapSize) + "^2 irradiance map";
    return "prefiltered 6x" + std::to_string(k.faceSize) + "^2, " + std::to_string(k.mipCount) +
           " mip" + (k.mipCount == 1 ? "" : "s") + ", " + std::to_string(k.specularSamples) +
           " samples, " + irradiance;
}

bool EnvironmentRequest::sameAs(const EnvironmentRequest& o) const {
    if (source != o.source) {
        return false;
    }
    if (source == EnvironmentSource::None) {
        return true;
    }
    if (!(knobs == o.knobs)) {
        return false;
    }
    if (source == EnvironmentSource::File) {
        return file == o.file;
    }
    return skyZenith == o.skyZenith && skyHorizon == o.skyHorizon;
}

std::string EnvironmentRequest::name() const {
    switch (source) {
    case EnvironmentSource::Sky:
        return "'sky'";
    case EnvironmentSource::File:
        return "'" + (file ? file->name : std::string()) + "'";
    case EnvironmentSource::None:
        break;
    }
    return "none";
}

EnvironmentRequest environmentRequest(const EnvironmentOptions& options, const Scene& scene,
                                      std::shared_ptr<const FloatImage> file) {
    EnvironmentRequest r;
    r.knobs = prefilterKnobs(options);
    r.source = options.source;
    if (options.source == EnvironmentSource::None) {
        r.noneReason = "env.source=none";
    } else if (options.source == EnvironmentSource::File && !file) {
        r.source = EnvironmentSource::None;
        r.noneReason = "env.source=file without --env FILE.hdr";
    } else if (options.source == EnvironmentSource::File) {
        r.file = std::move(file);
    } else {
        r.skyZenith = scene.skyZenith;
        r.skyHorizon = scene.skyHorizon;
    }
    return r;
}

} // namespace cliphud
