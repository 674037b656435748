#include "app/tracking/foxglove/foxglove_session.h"

#include "render/printable.h"

namespace cliphud {
namespace {

std::string_view withoutSlash(std::string_view topic) {
    return !topic.empty() && topic[0] == '/' ? topic.substr(1) : topic;
}

bool topicMatches(const std::string& want, const std::string& topic) {
    return want.empty() || withoutSlash(want) == withoutSlash(topic);
}

// foxglove.SceneUpdate, and ROS's foxglove_msgs/msg/SceneUpdate (what foxglove_bridge sends,
// in cdr): worth a note when it cannot be read, as the feed would otherwise just stay empty.
bool looksLikeSceneUpdate(std::string_view schemaName) {
    constexpr std::string_view kTail = "SceneUpdate";
    return schemaName.size() >= kTail.size() &&
           schemaName.substr(schemaName.size() - kTail.size()) == kTail;
}

} // namespace

bool FoxgloveSession::wanted(const FoxgloveChannel& channel, const std::string& topic) {
    return channel.schemaName == kSceneUpdateSchema && channel.encoding == "json" &&
           topicMatches(topic, channel.topic);
}

FoxgloveSession::Reply FoxgloveSession::onText(std::string_view text) {
    Reply reply;
    FoxgloveServerText message;
    reply.error = parseFoxgloveServerText(text, message);
    if (!reply.error.empty()) {
        return reply;
    }
    switch (message.op) {
    case FoxgloveServerText::Op::ServerInfo:
        reply.notes.push_back("server '" + printable(message.name) + "'");
        break;
    case FoxgloveServerText::Op::Status:
        if (message.level > 0) {
            reply.notes.push_back(std::string("server ") +
                                  (message.level == 1 ? "warning" : "error") + ": " +
                                  message.message);
        }
        break;
    case FoxgloveServerText::Op::Advertise: {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> subscribe;
        std::vector<std::uint32_t> unsubscribe;
        for (const FoxgloveChannel& c : message.channels) {
            auto held = mSubscriptionOf.find(c.id);
            if (wanted(c, mTopic)) {
                if (held != mSubscriptionOf.end()) {
                    continue; // advertised again as it was
                }
                if (mSubscriptionOf.size() >= kMaxFoxgloveChannels) {
                    reply.error = "advertise: more than " + std::to_string(kMaxFoxgloveChannels) +
                                  " SceneUpdate channels; the rest are not subscribed";
                    continue;
                }
                const std::uint32_t sub = mNextSubscription++;
                mSubscriptionOf[c.id] = sub;
                mChannelOf[sub] = c.id;
                subscribe.emplace_back(sub, c.id);
                reply.notes.push_back("subscribed to " + printable(c.topic) + " (channel " +
                                      std::to_string(c.id) + ")");
                continue;
            }
            if (held != mSubscriptionOf.end()) { // the same id now names something else
                unsubscribe.push_back(held->second);
                mChannelOf.erase(held->second);
                mSubscriptionOf.erase(held);
            }
            if (looksLikeSceneUpdate(c.schemaName) && topicMatches(mTopic, c.topic) &&
                mNamedTopics.size() < 100 && mNamedTopics.insert(c.topic).second) {
                reply.notes.push_back("topic " + printable(c.topic) + " carries " +
                                      printable(c.schemaName) + " in '" + printable(c.encoding) +
                                      "': only " + kSceneUpdateSchema +
                                      " in json is read, not subscribed");
            }
        }
        if (!unsubscribe.empty()) {
            reply.send.push_back(foxgloveUnsubscribe(unsubscribe));
        }
        if (!subscribe.empty()) {
            reply.send.push_back(foxgloveSubscribe(subscribe));
        }
        break;
    }
    case FoxgloveServerText::Op::Unadvertise:
        for (std::uint32_t channel : message.channelIds) {
            auto held = mSubscriptionOf.find(channel);
            if (held != mSubscriptionOf.end()) {
                reply.notes.push_back("channel " + std::to_string(channel) +
                                      " unadvertised; waiting for it to come back");
                mChannelOf.erase(held->second);
                mSubscriptionOf.erase(held);
            }
        }
        break;
    case FoxgloveServerText::Op::Other:
        break;
    }
    return reply;
}

bool FoxgloveSession::onBinary(std::string_view bytes, std::string_view& payload,
                               std::string& error) {
    FoxgloveServerBinary message;
    error = parseFoxgloveServerBinary(bytes, message);
    if (!error.empty() || message.op != FoxgloveServerBinary::Op::MessageData ||
        mChannelOf.find(message.subscriptionId) == mChannelOf.end()) {
        return false;
    }
    payload = message.payload;
    return true;
}

void FoxgloveSession::reset() {
    mSubscriptionOf.clear();
    mChannelOf.clear();
    mNamedTopics.clear();
}

} // namespace cliphud
