#include "app/tracking/foxglove/foxglove_client.h"

#include <stdexcept>

namespace cliphud {

FoxgloveClient::FoxgloveClient(const FeedSpec& spec, Handler) {
    throw std::runtime_error("feed " + spec.name() + ": not built yet");
}

FoxgloveClient::~FoxgloveClient() = default;

} // namespace cliphud
