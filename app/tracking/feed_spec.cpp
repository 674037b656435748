#include "app/tracking/feed_spec.h"

#include "app/exit_codes.h"
#include "render/printable.h"

#include <arpa/inet.h>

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

} // namespace

std::string FeedSpec::name() const {
    std::string where = address == "127.0.0.1" ? "" : address + ":";
    switch (source) {
    case Source::Udp:
        return std::string(format == Format::Osi ? "osi+udp:" : "udp:") + where +
               std::to_string(port);
    case Source::File:
        return "file:" + path;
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
    if (startsWith(text, "osi+udp:") && parseListenAddress(text.substr(8), spec)) {
        spec.source = FeedSpec::Source::Udp;
        spec.format = FeedSpec::Format::Osi;
        return spec;
    }
    if (startsWith(text, "file:") && text.size() > 5) {
        spec.source = FeedSpec::Source::File;
        spec.path = text.substr(5);
        const std::string ext = ".osi";
        if (spec.path.size() > ext.size() &&
            spec.path.compare(spec.path.size() - ext.size(), ext.size(), ext) == 0) {
            spec.format = FeedSpec::Format::Osi;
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
    throw UsageError("--feed: expected stdin, udp:[ADDR:]PORT, osi+udp:[ADDR:]PORT, file:PATH "
                     "or ws://HOST:PORT[/TOPIC] (PORT 1-65535), got '" +
                     printable(text) + "'");
}

} // namespace cliphud
