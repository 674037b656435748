#include "app/tracking/osi/osi_message.h"

namespace cliphud {

std::string decodeOsiMessage(std::string_view, const OsiOptions&, std::vector<TrackUpdate>&) {
    return "OSI: not read yet";
}

bool OsiDatagrams::add(std::string_view datagram, std::string& message, std::string&) {
    message.assign(datagram);
    return true;
}

} // namespace cliphud
