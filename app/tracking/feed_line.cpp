#include "app/tracking/feed_line.h"

#include "app/io/file_bytes.h"
#include "app/tracking/foxglove/scene_update.h"
#include "app/tracking/track_json.h"

#include <nlohmann/json.hpp>

namespace cliphud {

FeedLine parseFeedLine(std::string_view line, std::size_t maxBytes) {
    FeedLine out;
    if (line.size() > maxBytes) {
        out.kind = FeedLine::Kind::Error;
        out.error = "line too long (" + std::to_string(line.size()) + " bytes, at most " +
                    std::to_string(maxBytes) + ")";
        return out;
    }
    std::size_t first = line.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) {
        return out;
    }
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(line.begin(), line.end());
    } catch (const nlohmann::json::exception&) {
        out.kind = FeedLine::Kind::Error;
        out.error = describeJsonError(line, JsonText::Line);
        return out;
    }
    if (!doc.is_object()) {
        out.kind = FeedLine::Kind::Error;
        out.error = "expected a JSON object with an id";
        return out;
    }
    if (!doc.contains("id") && (doc.contains("entities") || doc.contains("deletions"))) {
        out.error = readSceneUpdate(doc, out.updates);
        out.kind = out.error.empty() ? FeedLine::Kind::Update : FeedLine::Kind::Error;
        return out;
    }
    out.updates.resize(1);
    out.error = readTrackUpdate(doc, true, out.updates[0]);
    out.kind = out.error.empty() ? FeedLine::Kind::Update : FeedLine::Kind::Error;
    return out;
}

} // namespace cliphud
