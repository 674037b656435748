#pragma once
// Sends datagrams to 127.0.0.1:PORT, as another program feeding `cliphud --feed udp:PORT`
// would, and finds a free port for it. Header-only so the soak (no GoogleTest) can use it as
// well as the tests.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <string>

namespace cliphud::test {

// A UDP socket bound to a free port of 127.0.0.1 (the port in `port`), or -1. Close it to hand
// the port to cliphud, or keep it open to make the port busy.
inline int bindFreeLoopbackPort(int& port) {
    int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof addr;
    if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&addr), len) != 0 ||
        getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
        if (fd >= 0) {
            close(fd);
        }
        return -1;
    }
    port = ntohs(addr.sin_port);
    return fd;
}

class UdpSender {
public:
    explicit UdpSender(int port) : mFd(socket(AF_INET, SOCK_DGRAM, 0)) {
        mTo.sin_family = AF_INET;
        mTo.sin_port = htons(std::uint16_t(port));
        mTo.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    }
    ~UdpSender() { close(mFd); }
    UdpSender(const UdpSender&) = delete;
    UdpSender& operator=(const UdpSender&) = delete;

    // False when the datagram was not handed to the kernel whole (loopback can still drop it).
    bool send(const std::string& datagram) {
        return sendto(mFd, datagram.data(), datagram.size(), 0,
                      reinterpret_cast<const sockaddr*>(&mTo),
                      sizeof mTo) == ssize_t(datagram.size());
    }

private:
    int mFd;
    sockaddr_in mTo{};
};

} // namespace cliphud::test
