#include "app/tracking/feed_replay.h"

#include "app/exit_codes.h"
#include "app/tracking/feed_line.h"
#include "app/tracking/feed_reader.h"
#include "app/tracking/feed_recorder.h"
#include "app/tracking/foxglove/scene_update.h"
#include "app/tracking/osi/osi_message.h"
#include "render/log.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

namespace cliphud {
namespace {

constexpr std::size_t kMaxReplayLineBytes = 2 * kMaxSceneUpdateBytes + 4096;

} // namespace

FeedReplay::FeedReplay(const FeedSpec& spec)
    : mSpec(spec), mName(spec.name()), mOsiDecoder(spec.osi) {
    mFile = std::fopen(spec.path.c_str(), "rb");
    if (!mFile) {
        throw BadInputError("feed " + mName + ": cannot read: " + std::strerror(errno));
    }
    if (spec.format == FeedSpec::Format::Osi) {
        std::fclose(mFile);
        mFile = nullptr;
        mTraceFile.open(spec.path, std::ios::binary);
        if (!mTraceFile) {
            throw BadInputError("feed " + mName + ": cannot read: " + std::strerror(errno));
        }
        mTrace = std::make_unique<OsiTraceReader>(mTraceFile);
    }
    logInfo("feed " + mName + ": replaying " +
            (spec.format == FeedSpec::Format::Osi ? "an OSI trace" : "JSON lines"));
    readNext();
}

FeedReplay::~FeedReplay() {
    if (mFile) {
        std::fclose(mFile);
    }
}

void FeedReplay::warn(const std::string& origin, const std::string& error) {
    ++mMalformed;
    if (mLimit.admit(FeedReader::now())) {
        logWarning(origin + ": " + error + " (skipped)");
    }
}

bool FeedReplay::readLine(std::string& line) {
    // A line over the limit is kept to one byte past it, which parseFeedLine reports. The
    // limit is a recorded Foxglove message's (a SceneUpdate of up to 16 MiB, escaped).
    line.clear();
    int c;
    while ((c = std::getc(mFile)) != EOF && c != '\n') {
        if (line.size() <= kMaxReplayLineBytes) {
            line += char(c);
        }
    }
    return c != EOF || !line.empty();
}

bool FeedReplay::readOsi(std::string& message) {
    std::string error;
    switch (mTrace->next(message, error)) {
    case OsiTraceReader::Result::Message:
        return true;
    case OsiTraceReader::Result::Error:
        warn("feed " + mName + " message " + std::to_string(mMessages + 1), error);
        return false;
    case OsiTraceReader::Result::End:
        break;
    }
    return false;
}

void FeedReplay::schedule(std::vector<TrackUpdate> updates, std::optional<double> arrival,
                          std::string origin) {
    if (!arrival) {
        // Arrives at its time relative to the file's first time, else with the line before.
        for (const TrackUpdate& u : updates) {
            if (u.time) {
                if (!mFirstTime) {
                    mFirstTime = *u.time;
                }
                arrival = *u.time - *mFirstTime;
                break;
            }
        }
    }
    const double at = arrival.value_or(mLastArrival);
    mLastArrival = at;
    for (TrackUpdate& u : updates) {
        mPending.push_back({std::move(u), origin, at});
    }
}

void FeedReplay::decodeOsi(const std::string& message, std::optional<double> arrival,
                           std::size_t number) {
    std::vector<TrackUpdate> updates;
    std::string origin = "feed " + mName + " message " + std::to_string(number);
    std::string error = mOsiDecoder.decode(message, updates);
    if (!error.empty()) {
        warn(origin, error);
        return;
    }
    schedule(std::move(updates), arrival, std::move(origin));
}

void FeedReplay::decodeLine(const std::string& line, std::size_t number) {
    std::string origin = "feed " + mName + " line " + std::to_string(number);
    // A record of --record-feed is an object with "arrival" and "line" or "osi"; anything
    // else is a feed line.
    if (line.find("\"arrival\"") != std::string::npos) {
        nlohmann::json doc = nlohmann::json::parse(line, nullptr, false);
        if (doc.is_object() && doc.contains("arrival") &&
            (doc.contains("line") || doc.contains("osi"))) {
            const nlohmann::json& a = doc["arrival"];
            const double arrival = a.is_number() ? a.get<double>() : NAN;
            if (!std::isfinite(arrival) || doc.size() != 2) {
                warn(origin, "a record needs a finite \"arrival\" and one \"line\" or \"osi\"");
                return;
            }
            if (doc.contains("osi")) {
                std::string bytes;
                if (!doc["osi"].is_string() ||
                    !decodeBase64(doc["osi"].get_ref<const std::string&>(), bytes)) {
                    warn(origin, "osi: expected the base64 of one OSI message");
                    return;
                }
                decodeOsi(bytes, arrival, number);
                return;
            }
            if (!doc["line"].is_string()) {
                warn(origin, "line: expected the feed line as a string");
                return;
            }
            FeedLine parsed =
                parseFeedLine(doc["line"].get_ref<const std::string&>(), kMaxSceneUpdateBytes);
            if (parsed.kind == FeedLine::Kind::Error) {
                warn(origin, parsed.error);
            } else if (parsed.kind == FeedLine::Kind::Update) {
                schedule(std::move(parsed.updates), arrival, std::move(origin));
            }
            return;
        }
    }
    FeedLine parsed = parseFeedLine(line, kMaxSceneUpdateBytes);
    if (parsed.kind == FeedLine::Kind::Error) {
        warn(origin, parsed.error);
    } else if (parsed.kind == FeedLine::Kind::Update) {
        schedule(std::move(parsed.updates), std::nullopt, std::move(origin));
    }
}

void FeedReplay::readNext() {
    std::string text;
    while (mPending.empty() && !mFinished) {
        const bool osi = mSpec.format == FeedSpec::Format::Osi;
        if (!(osi ? readOsi(text) : readLine(text))) {
            mFinished = true;
            logInfo("feed " + mName + ": end of the replay after " + std::to_string(mMessages) +
                    (osi ? " messages (" : " lines (") + std::to_string(mMalformed) +
                    " malformed)");
            break;
        }
        ++mMessages;
        if (osi) {
            decodeOsi(text, std::nullopt, mMessages);
        } else {
            decodeLine(text, mMessages);
        }
    }
}

void FeedReplay::release(double now, std::vector<FeedItem>& out) {
    while (!mPending.empty() && mPending.front().arrival <= now) {
        for (FeedItem& item : mPending) {
            out.push_back(std::move(item));
        }
        mPending.clear();
        readNext();
    }
    if (std::size_t n = mLimit.takeSuppressed(FeedReader::now())) {
        logWarning("feed " + mName + ": " + std::to_string(n) +
                   " more malformed lines skipped without a message");
    }
}

} // namespace cliphud
