#include "app/io/stats_file.h"

#include "app/exit_codes.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace cliphud {

StatsFile::StatsFile(std::filesystem::path path, std::string device)
    : mPath(std::move(path)), mDevice(std::move(device)) {}

namespace {

// A row's value as JSON: true/false, a number, or the choice's word.
nlohmann::json settingValue(const SettingSpec& spec, double value) {
    switch (spec.type) {
    case SettingType::Bool:
        return value != 0.0;
    case SettingType::Int:
        return (long long)value;
    case SettingType::Float:
        return value;
    case SettingType::Choice:
        break;
    }
    return spec.choices[std::size_t(value)];
}

} // namespace

void StatsFile::add(const FrameStats& frame, const Settings& settings) {
    mFrames.push_back(frame);
    std::vector<double> values;
    for (const SettingSpec& spec : settingSpecs()) {
        values.push_back(spec.read(settings.options())); // no look-up by key
    }
    mSettings.push_back(std::move(values));
}

void StatsFile::write() const {
    using nlohmann::json;
    json doc;
    doc["device"] = mDevice;
    const std::vector<SettingSpec>& rows = settingSpecs();
    doc["settings"] = json::object();
    if (!mSettings.empty()) {
        for (std::size_t r = 0; r < rows.size(); ++r) {
            doc["settings"][rows[r].key] = settingValue(rows[r], mSettings[0][r]);
        }
    }
    doc["frames"] = json::array();
    for (std::size_t i = 0; i < mFrames.size(); ++i) {
        const FrameStats& f = mFrames[i];
        json frame;
        frame["frame"] = f.frame;
        frame["sceneSeconds"] = f.sceneSeconds;
        frame["size"] = {f.width, f.height};
        frame["clock"] = f.clock.empty() ? json(nullptr) : json(f.clock);
        frame["passes"] = json::array();
        for (const PassRecord& p : f.passes) {
            json pass{{"name", p.name}, {"ran", !p.culled}, {"why", p.reason}};
            pass["ms"] = p.milliseconds >= 0.0 ? json(p.milliseconds) : json(nullptr);
            frame["passes"].push_back(pass);
        }
        frame["targets"] = json::array();
        for (const TargetRecord& t : f.targets) {
            frame["targets"].push_back({{"name", t.name},
                                        {"format", formatName(t.desc.format)},
                                        {"width", t.desc.width},
                                        {"height", t.desc.height},
                                        {"samples", t.desc.samples},
                                        {"bytes", t.desc.byteSize()}});
        }
        frame["transientPeakBytes"] = f.transientPeakBytes;
        frame["targetPoolBytes"] = f.poolBytes;
        frame["sceneTextureBytes"] = f.textureBytes;
        frame["draws"] = {{"visible", f.drawsVisible},
                          {"culled", f.drawsCulled},
                          {"triangles", f.trianglesDrawn}};
        if (f.lodObjects > 0) {
            // Only a scene with MSFT_lod levels (and render.lod on) chooses among them.
            frame["levelsOfDetail"] = {
                {"objects", f.lodObjects}, {"coarser", f.lodCoarser}, {"hidden", f.lodHidden}};
        }
        if (f.instanceBytes > 0) {
            // Only a scene with EXT_mesh_gpu_instancing does this work.
            frame["draws"]["instances"] = f.instancesDrawn;
            frame["instanceBytes"] = f.instanceBytes;
        }
        frame["lights"] = {{"count", f.lightCount}, {"bufferBytes", f.lightBufferBytes}};
        if (f.clusterBufferBytes > 0) {
            // Only a frame that ran light-cull holds the clusters.
            frame["lights"]["clusterBytes"] = f.clusterBufferBytes;
            frame["lights"]["clusterIndicesDropped"] = f.clusterIndicesDropped;
        }
        if (f.deformedDraws > 0) {
            frame["deform"] = {{"draws", f.deformedDraws},
                               {"vertices", f.deformedVertices},
                               {"bufferBytes", f.deformBufferBytes}};
        }
        if (f.shadowTextures > 0) {
            // Only a frame where some light casts onto a visible receiver holds shadow maps;
            // their passes' times are in "passes" (shadow-cascades, shadow-spots).
            frame["shadows"] = {{"views", f.shadowViews},
                                {"textures", f.shadowTextures},
                                {"bytes", f.shadowBytes},
                                {"spotsWithoutTile", f.spotsWithoutTile}};
        }
        frame["settingsChanged"] = json::object();
        for (std::size_t r = 0; i > 0 && r < rows.size(); ++r) {
            if (mSettings[i][r] != mSettings[i - 1][r]) {
                frame["settingsChanged"][rows[r].key] = settingValue(rows[r], mSettings[i][r]);
            }
        }
        doc["frames"].push_back(frame);
    }
    std::string text = doc.dump(2) + "\n";
    std::filesystem::path partial = mPath;
    partial += ".partial";
    std::FILE* file = std::fopen(partial.c_str(), "wb");
    if (file == nullptr) {
        throw OutputError(mPath.string() + ": cannot write: " + std::strerror(errno));
    }
    bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
    ok = std::fflush(file) == 0 && ok;
    int saved = errno;
    ok = std::fclose(file) == 0 && ok;
    std::error_code ec;
    if (ok) {
        std::filesystem::rename(partial, mPath, ec);
    }
    if (!ok || ec) {
        std::remove(partial.c_str());
        throw OutputError(mPath.string() + ": cannot write: " +
                          (ec ? ec.message() : std::string(std::strerror(saved))));
    }
}

} // namespace cliphud
