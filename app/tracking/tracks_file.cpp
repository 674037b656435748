#include "app/tracking/tracks_file.h"

#include "app/exit_codes.h"
#include "app/io/file_bytes.h"
#include "render/printable.h"
#include "app/tracking/track_json.h"

#include <nlohmann/json.hpp>

#include <map>

namespace cliphud {
namespace {

constexpr std::size_t kMaxTracksFileBytes = std::size_t(64) << 20;

} // namespace

std::vector<TrackFileEntry> parseTracksFile(std::string_view text, const std::string& name) {
    using nlohmann::json;
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::exception&) {
        throw BadInputError(name + ": " + describeJsonError(text));
    }
    if (!doc.is_object()) {
        throw BadInputError(name + ": expected an object {\"objects\": [...]}");
    }
    for (const auto& item : doc.items()) {
        if (item.key() != "objects") {
            throw BadInputError(name + ": " + printable(item.key()) +
                                ": unknown field (known: objects)");
        }
    }
    auto objects = doc.find("objects");
    if (objects == doc.end() || !objects->is_array()) {
        throw BadInputError(name + ": objects: expected an array of tracked objects");
    }
    std::vector<TrackFileEntry> entries;
    std::map<std::string, std::size_t> firstIndex;
    for (std::size_t i = 0; i < objects->size(); ++i) {
        TrackFileEntry entry;
        entry.where = name + ": objects[" + std::to_string(i) + "]";
        if (!(*objects)[i].is_object()) {
            throw BadInputError(entry.where + ": expected an object with an id");
        }
        std::string error = readTrackUpdate((*objects)[i], false, entry.update);
        if (!error.empty()) {
            throw BadInputError(entry.where + "." + error);
        }
        auto [it, fresh] = firstIndex.emplace(entry.update.id, i);
        if (!fresh) {
            throw BadInputError(entry.where + ".id: '" + printable(entry.update.id) +
                                "' is already used by objects[" + std::to_string(it->second) + "]");
        }
        entries.push_back(std::move(entry));
    }
    return entries;
}

std::vector<TrackFileEntry> loadTracksFile(const std::string& path) {
    std::vector<unsigned char> bytes;
    std::string error;
    if (!readFileBytes(path, kMaxTracksFileBytes, bytes, error)) {
        throw BadInputError(path + ": " + error);
    }
    return parseTracksFile(
        std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

} // namespace cliphud
