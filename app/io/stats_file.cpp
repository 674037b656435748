#include "app/io/stats_file.h"

#include "app/exit_codes.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace cliphud {

StatsFile::StatsFile(std::filesystem::path path, std::string device)
    : mPath(std::move(path)), mDevice(std::move(device)) {}

void StatsFile::add(const FrameStats& frame) {
    mFrames.push_back(frame);
}

void StatsFile::write() const {
    using nlohmann::json;
    json doc;
    doc["device"] = mDevice;
    doc["frames"] = json::array();
    for (const FrameStats& f : mFrames) {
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
        frame["draws"] = {{"visible", f.drawsVisible}, {"culled", f.drawsCulled}};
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
