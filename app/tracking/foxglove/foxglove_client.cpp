#include "app/tracking/foxglove/foxglove_client.h"

#include "app/tracking/foxglove/foxglove_session.h"
#include "app/tracking/rate_limit.h"
#include "render/log.h"

// websocketpp runs on standalone Asio (libasio-dev) rather than Boost's when this is defined.
#define ASIO_STANDALONE
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include <chrono>
#include <exception>
#include <future>
#include <thread>

namespace cliphud {
namespace {

using Client = websocketpp::client<websocketpp::config::asio_client>;

constexpr long kRetryMs = 1000;
// How long the destructor lets a clean close take before it stops the I/O loop outright.
constexpr std::chrono::milliseconds kStopGrace{300};

double steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

// Everything below runs on the I/O thread (endpoint.run()), except construction and the
// destructor's post/stop: websocketpp's handlers and this state need no locks that way.
struct FoxgloveClient::Impl {
    Impl(const FeedSpec& spec, Handler onMessage)
        : name("feed " + spec.name()),
          uri("ws://" + spec.address + ":" + std::to_string(spec.port) + "/"), session(spec.topic),
          handler(std::move(onMessage)) {}

    void connect();
    void retryLater(const std::string& why);
    void receive(websocketpp::connection_hdl hdl, const Client::message_ptr& message);
    void skip(const std::string& error);

    const std::string name;
    const std::string uri;
    FoxgloveSession session;
    Handler handler;
    Client endpoint;
    websocketpp::connection_hdl connection;
    Client::timer_ptr retry;
    bool stopping = false;
    bool outageLogged = false;  // one warning per outage, until a connection opens again
    RateLimit outages{2, 10.0}; // a server that accepts and drops at once costs 2 lines/10 s
    RateLimit badMessages{5, 1.0};
    std::promise<void> ran;
    std::thread thread;
};

void FoxgloveClient::Impl::connect() {
    if (stopping) {
        return;
    }
    websocketpp::lib::error_code ec;
    Client::connection_ptr con = endpoint.get_connection(uri, ec);
    if (ec) {
        logWarning(name + ": cannot connect to " + uri + ": " + ec.message());
        return; // a malformed address stays malformed: no retry
    }
    con->add_subprotocol(kFoxgloveSubprotocol, ec);
    con->set_open_handler([this](websocketpp::connection_hdl) {
        outageLogged = false;
        logInfo(name + ": connected");
    });
    con->set_fail_handler([this](websocketpp::connection_hdl hdl) {
        websocketpp::lib::error_code why;
        Client::connection_ptr c = endpoint.get_con_from_hdl(hdl, why);
        retryLater("cannot connect to " + uri + ": " + (c ? c->get_ec().message() : why.message()));
    });
    con->set_close_handler([this](websocketpp::connection_hdl hdl) {
        websocketpp::lib::error_code why;
        Client::connection_ptr c = endpoint.get_con_from_hdl(hdl, why);
        std::string reason =
            c ? websocketpp::close::status::get_string(c->get_remote_close_code()) : why.message();
        retryLater("connection closed (" + reason + ")");
    });
    con->set_message_handler(
        [this](websocketpp::connection_hdl hdl, Client::message_ptr m) { receive(hdl, m); });
    connection = con->get_handle();
    endpoint.connect(con);
}

void FoxgloveClient::Impl::retryLater(const std::string& why) {
    session.reset();
    if (stopping) {
        return;
    }
    if (!outageLogged && outages.admit(steadySeconds())) {
        logWarning(name + ": " + why + "; trying again every second");
    }
    outageLogged = true;
    retry = endpoint.set_timer(kRetryMs, [this](const websocketpp::lib::error_code& ec) {
        if (!ec) {
            connect();
        }
    });
}

void FoxgloveClient::Impl::skip(const std::string& error) {
    if (badMessages.admit(steadySeconds())) {
        logWarning(name + ": server message: " + error + " (skipped)");
    }
}

void FoxgloveClient::Impl::receive(websocketpp::connection_hdl hdl,
                                   const Client::message_ptr& message) {
    const std::string& bytes = message->get_payload();
    if (message->get_opcode() == websocketpp::frame::opcode::text) {
        FoxgloveSession::Reply reply = session.onText(bytes);
        for (const std::string& text : reply.send) {
            websocketpp::lib::error_code ec; // a failed send means the connection is closing
            endpoint.send(hdl, text, websocketpp::frame::opcode::text, ec);
        }
        for (const std::string& note : reply.notes) {
            logInfo(name + ": " + note);
        }
        if (!reply.error.empty()) {
            skip(reply.error);
        }
        return;
    }
    std::string_view payload;
    std::string error;
    if (session.onBinary(bytes, payload, error)) {
        try {
            handler(payload);
        } catch (const std::exception& e) {
            skip(e.what());
        }
    } else if (!error.empty()) {
        skip(error);
    }
}

FoxgloveClient::FoxgloveClient(const FeedSpec& spec, Handler onMessage)
    : mImpl(std::make_unique<Impl>(spec, std::move(onMessage))) {
    Impl& s = *mImpl;
    s.endpoint.clear_access_channels(websocketpp::log::alevel::all);
    s.endpoint.clear_error_channels(websocketpp::log::elevel::all);
    s.endpoint.init_asio();
    s.endpoint.start_perpetual(); // the loop waits for work between attempts
    s.endpoint.set_max_message_size(kMaxFoxgloveMessageBytes);
    asio::post(s.endpoint.get_io_service(), [&s] { s.connect(); });
    s.thread = std::thread([&s] {
        try {
            s.endpoint.run();
        } catch (const std::exception& e) {
            logError(s.name + ": the WebSocket client stopped: " + e.what());
        }
        s.ran.set_value();
    });
}

FoxgloveClient::~FoxgloveClient() {
    Impl& s = *mImpl;
    std::future<void> done = s.ran.get_future();
    asio::post(s.endpoint.get_io_service(), [&s] {
        s.stopping = true;
        if (s.retry) {
            s.retry->cancel();
        }
        websocketpp::lib::error_code ec; // not open (still connecting, or gone): nothing to close
        s.endpoint.close(s.connection, websocketpp::close::status::going_away, "", ec);
    });
    s.endpoint.stop_perpetual();
    if (done.wait_for(kStopGrace) != std::future_status::ready) {
        s.endpoint.stop(); // a connect or close still in flight: drop it
    }
    s.thread.join();
}

} // namespace cliphud
