#include "render/scene/gltf_context.h"

#include "render/log.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace cliphud::gltf {
namespace {

constexpr std::size_t kMaxMessageChars = 400;

// The file's name as given, but on one line; unlike a message it is never shortened.
std::string flatName(std::string name) {
    for (char& c : name) {
        if (c == '\n' || c == '\r') {
            c = ' ';
        }
    }
    return name;
}

} // namespace

ImportContext::ImportContext(std::string displayName) : mDisplayName(std::move(displayName)) {}

void ImportContext::fail(const std::string& problem) const {
    throw SceneError(flatName(mDisplayName) + ": " + oneLine(problem));
}

void ImportContext::warnOnce(const std::string& kind, const std::string& message) {
    auto [it, inserted] = mWarnings.try_emplace(kind);
    if (inserted) {
        it->second.first = message;
        mWarningOrder.push_back(kind);
    } else {
        ++it->second.more;
    }
}

void ImportContext::flushWarnings() {
    for (const std::string& kind : mWarningOrder) {
        const Warning& w = mWarnings[kind];
        std::string line = flatName(mDisplayName) + ": " + oneLine(w.first);
        if (w.more > 0) {
            line += " (and " + std::to_string(w.more) + " more like it)";
        }
        logWarning(line);
    }
    mWarningOrder.clear();
    mWarnings.clear();
}

void ImportContext::reserveDecoded(std::size_t bytes, const std::string& what) {
    if (bytes > mDecodeBudget) {
        fail(what + " would take the decoded geometry and animation past " +
             std::to_string(mDecodeBudgetStart >> 20) +
             " MiB, more than a file of this size can describe");
    }
    mDecodeBudget -= bytes;
}

std::string describe(const char* kind, std::size_t index, const std::string& name) {
    std::string out = std::string(kind) + " " + std::to_string(index);
    if (!name.empty()) {
        out += " '" + name + "'";
    }
    return out;
}

std::string oneLine(const std::string& text) {
    std::string out;
    out.reserve(std::min(text.size(), kMaxMessageChars + 8));
    for (std::size_t i = 0; i < text.size() && out.size() < kMaxMessageChars; ++i) {
        char c = text[i];
        if (c == '\n' || c == '\r') {
            // Runs of line breaks (tinygltf ends every message with one) become one separator.
            while (i + 1 < text.size() && (text[i + 1] == '\n' || text[i + 1] == '\r')) {
                ++i;
            }
            if (i + 1 < text.size()) {
                out += "; ";
            }
            continue;
        }
        if (text.compare(i, 5, "data:") == 0 &&
            (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1])))) {
            // A data: URI can be the whole file; keep its media type only.
            std::size_t comma = text.find(',', i);
            std::size_t end = text.find_first_of(" \n\r'\"", i);
            if (comma != std::string::npos && (end == std::string::npos || comma < end)) {
                out += text.substr(i, std::min(comma + 1 - i, std::size_t(64))) + "...";
                i = (end == std::string::npos ? text.size() : end) - 1;
                continue;
            }
        }
        out += c == '\t' ? ' ' : c;
    }
    if (out.size() >= kMaxMessageChars) {
        out += "...";
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';')) {
        out.pop_back();
    }
    return out;
}

void ResourceLog::recordFailure(const std::string& path, const std::string& why) {
    mFailures[path] = why;
    mLast = why;
}

std::string ResourceLog::failureFor(const std::string& rawUri) const {
    // tinygltf asks for the percent-decoded URI ("my%20road.png" as "my road.png").
    std::string uri;
    for (std::size_t i = 0; i < rawUri.size(); ++i) {
        if (rawUri[i] == '%' && i + 2 < rawUri.size() &&
            std::isxdigit(static_cast<unsigned char>(rawUri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(rawUri[i + 2]))) {
            uri += char(std::stoi(rawUri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            uri += rawUri[i];
        }
    }
    for (const auto& [path, why] : mFailures) {
        if (path == uri || (path.size() > uri.size() &&
                            path.compare(path.size() - uri.size(), uri.size(), uri) == 0 &&
                            path[path.size() - uri.size() - 1] == '/')) {
            return why;
        }
    }
    return {};
}

} // namespace cliphud::gltf
