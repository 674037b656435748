#include "app/tracking/feed_spec.h"

#include "app/exit_codes.h"
#include "render/printable.h"

#include <arpa/inet.h>

#include <utility>
#include <vector>

namespace cliphud {
namespace {

bool parsePort(const std::string& digits, int& port) {
    if (digits.empty() || digits.size() > 5 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
        return false;
    }
    port = std::stoi(digits);
    return port >= 1 && port <= 65535;
}

// "[ADDR:]PORT" with ADDR a dotted IPv4 address.
bool parseListenAddress(const std::string& text, FeedSpec& spec) {
    std::size_t colon = text.rfind(':');
    std::string address = colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
    in_addr parsed{};
    if (inet_pton(AF_INET, address.c_str(), &parsed) != 1) {
        return false;
    }
    spec.address = address;
    return parsePort(colon == std::string::npos ? text : text.substr(colon + 1), spec.port);
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

using OsiSuffixes = std::vector<std::pair<std::string, std::string>>;

// Strips the trailing ",axes=...", ",message=..." suffixes (osi_options.h) off `text`, in the
// order given.
OsiSuffixes takeOsiSuffixes(std::string& text) {
    OsiSuffixes found;
    for (std::size_t comma; (comma = text.rfind(',')) != std::string::npos;) {
        const std::string option = text.substr(comma + 1);
        const std::size_t equals = option.find('=');
        const std::string key = option.substr(0, equals);
        if (equals == std::string::npos || (key != "axes" && key != "message")) {
            break;
        }
        found.emplace(found.begin(), key, option.substr(equals + 1));
        text.erase(comma);
    }
    return found;
}

// Throws UsageError for a bad value.
void applyOsiSuffixes(const OsiSuffixes& suffixes, OsiOptions& options) {
    for (const auto& [key, value] : suffixes) {
        if (std::string e = setOsiOption(options, key, value); !e.empty()) {
            throw UsageError("--feed: " + e);
        }
    }
}

// OSI's trace file naming convention: <timestamp>_<type>_..., type sv or gt.
OsiOptions::Message messageFromTraceName(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::size_t first = name.find('_');
    if (first != std::string::npos) {
        const std::string type = name.substr(first + 1, name.find('_', first + 1) - first - 1);
        if (type == "sv") {
            return OsiOptions::Message::SensorView;
        }
        if (type == "gt") {
            return OsiOptions::Message::GroundTruth;
        }
    }
    return OsiOptions::Message::Auto;
}

} // namespace

std::string FeedSpec::name() const {
    std::string where = address == "127.0.0.1" ? "" : address + ":";
    switch (source) {
    case Source::Udp:
        return std::string(format == Format::Osi ? "osi+udp:" : "udp:") + where +
               std::to_string(port) + (format == Format::Osi ? osiOptionsSuffix(osi) : "");
    case Source::File:
        return "file:" + path + (format == Format::Osi ? osiOptionsSuffix(osi) : "");
    case Source::WebSocket:
        return "ws://" + address + ":" + std::to_string(port) + topic;
    case Source::Stream:
        break;
    }
    return fd == 0 ? "stdin" : "fd " + std::to_string(fd);
}

FeedSpec parseFeedSpec(const std::string& text) {
    FeedSpec spec;
    if (text == "stdin" || text == "-") {
        return spec;
    }
    if (startsWith(text, "udp:") && parseListenAddress(text.substr(4), spec)) {
        spec.source = FeedSpec::Source::Udp;
        return spec;
    }
    if (startsWith(text, "osi+udp:")) {
        std::string rest = text.substr(8);
        applyOsiSuffixes(takeOsiSuffixes(rest), spec.osi);
        if (parseListenAddress(rest, spec)) {
            spec.source = FeedSpec::Source::Udp;
            spec.format = FeedSpec::Format::Osi;
            return spec;
        }
    }
    if (startsWith(text, "file:") && text.size() > 5) {
        spec.source = FeedSpec::Source::File;
        spec.path = text.substr(5);
        const OsiSuffixes suffixes = takeOsiSuffixes(spec.path);
        const std::string ext = ".osi";
        if (spec.path.size() > ext.size() &&
            spec.path.compare(spec.path.size() - ext.size(), ext.size(), ext) == 0) {
            spec.format = FeedSpec::Format::Osi;
            spec.osi.message = messageFromTraceName(spec.path);
            applyOsiSuffixes(suffixes, spec.osi);
        } else if (!suffixes.empty()) {
            throw UsageError("--feed: axes= and message= are for OSI feeds (osi+udp:, or a "
                             "file:PATH.osi), not '" +
                             printable(text) + "'");
        }
        return spec;
    }
    if (startsWith(text, "ws://")) {
        std::string rest = text.substr(5);
        std::size_t slash = rest.find('/');
        std::string hostPort = rest.substr(0, slash);
        std::size_t colon = hostPort.rfind(':');
        if (colon != std::string::npos && colon > 0 &&
            hostPort.find_first_of(" /?#@") == std::string::npos &&
            parsePort(hostPort.substr(colon + 1), spec.port)) {
            spec.source = FeedSpec::Source::WebSocket;
            spec.address = hostPort.substr(0, colon);
            spec.topic = slash == std::string::npos ? "" : rest.substr(slash);
            if (spec.topic == "/") {
                spec.topic.clear();
            }
            return spec;
        }
    }
    throw UsageError("--feed: expected stdin, udp:[ADDR:]PORT, osi+udp:[ADDR:]PORT[,OPTIONS], "
                     "file:PATH[,OPTIONS] or ws://HOST:PORT[/TOPIC] (PORT 1-65535; OPTIONS "
                     "for OSI: axes=-z-x+y, message=auto|groundtruth|sensorview), got '" +
                     printable(text) + "'");
}

} // namespace cliphud
