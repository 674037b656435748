#pragma once
// Runs scripts/node/foxglove_scene_server.mjs (a real Foxglove WebSocket server, npm
// @foxglove/ws-protocol, publishing scripted SceneUpdates) as a child process for the tests of
// the Foxglove client, and stops it when the object goes. Header-only, POSIX.

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace cliphud::test {

// A TCP port of 127.0.0.1 that was free a moment ago (for a server started later).
inline int freeTcpPort() {
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof addr;
    int port = 0;
    if (fd >= 0 && bind(fd, reinterpret_cast<sockaddr*>(&addr), len) == 0 &&
        getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
        port = ntohs(addr.sin_port);
    }
    if (fd >= 0) {
        close(fd);
    }
    return port;
}

class FoxgloveServer {
public:
    // `args` after the script (e.g. {"--port", "0", "--readvertise"}). Waits for the "port N"
    // line; on failure port() is 0 and error() says why.
    FoxgloveServer(const std::string& sourceDir, const std::vector<std::string>& args) {
        int out[2];
        if (pipe(out) != 0) {
            mError = "pipe failed";
            return;
        }
        std::vector<std::string> argv = {"node",
                                         sourceDir + "/scripts/node/foxglove_scene_server.mjs"};
        argv.insert(argv.end(), args.begin(), args.end());
        mPid = fork();
        if (mPid == 0) {
            dup2(out[1], 1);
            close(out[0]);
            close(out[1]);
            std::vector<char*> cargv;
            for (std::string& a : argv) {
                cargv.push_back(a.data());
            }
            cargv.push_back(nullptr);
            execvp("node", cargv.data());
            _exit(127);
        }
        close(out[1]);
        mOut = out[0];
        std::string line;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (line.find('\n') == std::string::npos &&
               std::chrono::steady_clock::now() < deadline) {
            pollfd p{mOut, POLLIN, 0};
            if (poll(&p, 1, 100) <= 0) {
                continue;
            }
            char buffer[256];
            ssize_t n = read(mOut, buffer, sizeof buffer);
            if (n <= 0) {
                break;
            }
            line.append(buffer, std::size_t(n));
        }
        if (line.rfind("port ", 0) == 0) {
            mPort = std::atoi(line.c_str() + 5);
        }
        if (mPort == 0) {
            int status = 0;
            std::string how = "no 'port N' line within 30 s";
            if (waitpid(mPid, &status, WNOHANG) == mPid) {
                mPid = -1;
                how = "it exited with " +
                      std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                      " (127: node not found; 3: run ./dev.sh install for its npm packages)";
            }
            mError = "the Foxglove test server did not start: " + how;
        }
    }
    ~FoxgloveServer() { stop(); }
    FoxgloveServer(const FoxgloveServer&) = delete;
    FoxgloveServer& operator=(const FoxgloveServer&) = delete;

    int port() const { return mPort; }
    const std::string& error() const { return mError; }

    // Ends the server (SIGTERM, then SIGKILL after 3 s) and waits for it.
    void stop() {
        if (mPid > 0) {
            kill(mPid, SIGTERM);
            int status = 0;
            for (int i = 0; i < 300 && waitpid(mPid, &status, WNOHANG) == 0; ++i) {
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
                if (i == 299) {
                    kill(mPid, SIGKILL);
                    waitpid(mPid, &status, 0);
                }
            }
            mPid = -1;
        }
        if (mOut >= 0) {
            close(mOut);
            mOut = -1;
        }
    }

private:
    pid_t mPid = -1;
    int mOut = -1;
    int mPort = 0;
    std::string mError;
};

} // namespace cliphud::test
