#include "app/tracking/foxglove/ws_protocol.h"

#include "app/io/file_bytes.h"
#include "render/printable.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace cliphud {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxNameBytes = 4096; // topics, encodings, schema names, server names

bool readId(const json& v, std::uint32_t& out) {
    if (!v.is_number()) {
        return false;
    }
    const double d = v.get<double>();
    if (!(d >= 0.0 && d <= 4294967295.0) || d != std::floor(d)) {
        return false;
    }
    out = std::uint32_t(d);
    return true;
}

bool readName(const json& object, const char* key, std::string& out) {
    auto it = object.find(key);
    if (it == object.end() || !it->is_string() ||
        it->get_ref<const std::string&>().size() > kMaxNameBytes) {
        return false;
    }
    out = it->get_ref<const std::string&>();
    return true;
}

std::string readChannels(const json& doc, std::vector<FoxgloveChannel>& out) {
    auto it = doc.find("channels");
    if (it == doc.end() || !it->is_array() || it->size() > kMaxFoxgloveChannels) {
        return "advertise: channels: expected an array of at most " +
               std::to_string(kMaxFoxgloveChannels) + " channels";
    }
    out.reserve(it->size());
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& c = (*it)[i];
        const std::string where = "advertise: channels[" + std::to_string(i) + "]";
        if (!c.is_object()) {
            return where + ": expected an object {id, topic, encoding, schemaName, schema}";
        }
        FoxgloveChannel channel;
        auto id = c.find("id");
        if (id == c.end() || !readId(*id, channel.id)) {
            return where + ".id: expected an integer 0..4294967295";
        }
        const char* const keys[3] = {"topic", "encoding", "schemaName"};
        std::string* const values[3] = {&channel.topic, &channel.encoding, &channel.schemaName};
        for (int k = 0; k < 3; ++k) {
            if (!readName(c, keys[k], *values[k])) {
                return where + "." + keys[k] + ": expected a string of at most 4096 bytes";
            }
        }
        out.push_back(std::move(channel));
    }
    return "";
}

std::string readChannelIds(const json& doc, std::vector<std::uint32_t>& out) {
    const char* what = "unadvertise: channelIds: expected an array of at most 10000 integers "
                       "0..4294967295";
    auto it = doc.find("channelIds");
    if (it == doc.end() || !it->is_array() || it->size() > kMaxFoxgloveChannels) {
        return what;
    }
    out.reserve(it->size());
    for (const json& v : *it) {
        std::uint32_t id = 0;
        if (!readId(v, id)) {
            return what;
        }
        out.push_back(id);
    }
    return "";
}

std::uint32_t readU32(const char* p) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) {
        v = (v << 8) | std::uint8_t(p[i]);
    }
    return v;
}

std::uint64_t readU64(const char* p) {
    return std::uint64_t(readU32(p)) | (std::uint64_t(readU32(p + 4)) << 32);
}

} // namespace

std::string parseFoxgloveServerText(std::string_view text, FoxgloveServerText& out) {
    out = FoxgloveServerText{};
    if (text.size() > kMaxFoxgloveMessageBytes) {
        return "message too long (" + std::to_string(text.size()) + " bytes, at most " +
               std::to_string(kMaxFoxgloveMessageBytes) + ")";
    }
    json doc = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded()) {
        return describeJsonError(text, JsonText::File);
    }
    std::string op;
    if (!doc.is_object() || !readName(doc, "op", op)) {
        return "expected a JSON object with an \"op\"";
    }
    if (op == "serverInfo") {
        out.op = FoxgloveServerText::Op::ServerInfo;
        if (!readName(doc, "name", out.name)) {
            return "serverInfo: name: expected a string of at most 4096 bytes";
        }
        return "";
    }
    if (op == "status") {
        out.op = FoxgloveServerText::Op::Status;
        std::uint32_t level = 0;
        auto it = doc.find("level");
        if (it == doc.end() || !readId(*it, level) || level > 2) {
            return "status: level: expected 0 (info), 1 (warning) or 2 (error)";
        }
        out.level = int(level);
        it = doc.find("message");
        if (it == doc.end() || !it->is_string()) {
            return "status: message: expected a string";
        }
        out.message = printable(it->get_ref<const std::string&>(), 400);
        return "";
    }
    if (op == "advertise") {
        out.op = FoxgloveServerText::Op::Advertise;
        return readChannels(doc, out.channels);
    }
    if (op == "unadvertise") {
        out.op = FoxgloveServerText::Op::Unadvertise;
        return readChannelIds(doc, out.channelIds);
    }
    out.name = op;
    return "";
}

std::string parseFoxgloveServerBinary(std::string_view bytes, FoxgloveServerBinary& out) {
    out = FoxgloveServerBinary{};
    if (bytes.empty()) {
        return "binary message: empty (expected an opcode byte)";
    }
    out.opcode = std::uint8_t(bytes[0]);
    if (out.opcode != 0x01) {
        return "";
    }
    constexpr std::size_t kHeader = 1 + 4 + 8;
    if (bytes.size() < kHeader) {
        return "message data: " + std::to_string(bytes.size()) +
               " bytes, shorter than its 13-byte header (opcode, subscription id, timestamp)";
    }
    out.op = FoxgloveServerBinary::Op::MessageData;
    out.subscriptionId = readU32(bytes.data() + 1);
    out.timestampNs = readU64(bytes.data() + 5);
    out.payload = bytes.substr(kHeader);
    return "";
}

std::string foxgloveSubscribe(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& subs) {
    json list = json::array();
    for (const auto& [id, channel] : subs) {
        list.push_back({{"id", id}, {"channelId", channel}});
    }
    return json{{"op", "subscribe"}, {"subscriptions", std::move(list)}}.dump();
}

std::string foxgloveUnsubscribe(const std::vector<std::uint32_t>& subscriptionIds) {
    return json{{"op", "unsubscribe"}, {"subscriptionIds", subscriptionIds}}.dump();
}

} // namespace cliphud
