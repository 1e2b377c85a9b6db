// The reaction service's network side (serve.h): Boost.Beast HTTP and WebSocket on one Asio
// thread; the frames go to the Batcher's compute thread and their reactions come back here.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <optional>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include "arflow/bvh.h"
#include "arflow/errors.h"
#include "arflow/serve.h"
#include "arflow/version.h"
#include "batcher.h"

namespace arflow {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

constexpr int kFrameFloats = kNumRows * 3;                    // 168
constexpr size_t kFrameBytes = kFrameFloats * sizeof(float);  // a binary frame
constexpr size_t kMaxQueuedReplies = 256;  // replies a client has not read yet before its session is closed
constexpr auto kHttpTimeout = std::chrono::seconds(30);
constexpr auto kShutdownGrace = std::chrono::milliseconds(400);

std::string error_json(const std::string& message) { return nlohmann::json{{"error", message}}.dump(); }

// The close frame's reason: at most 123 bytes (RFC 6455 5.5), cut at a character boundary.
std::string close_reason(std::string text) {
  if (text.size() <= 123) return text;
  size_t n = 120;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return text.substr(0, n) + "...";
}

std::string f32_bytes(const torch::Tensor& frame) {  // [56,3] -> 168 float32, this machine's order
  auto f = frame.to(torch::kFloat32).contiguous();
  return std::string(reinterpret_cast<const char*>(f.data_ptr<float>()), kFrameBytes);
}

}  // namespace

class WsSession;

struct ServerState {
  // Declared before the context, whose destruction ends the sessions still in its handlers.
  std::shared_ptr<const StreamEngine> engine;
  ServeOptions options;
  std::atomic<int64_t> open{0};
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  asio::signal_set signals{io};
  asio::steady_timer grace{io};
  std::vector<std::weak_ptr<WsSession>> sessions;  // io thread only: for the shutdown's closes
  bool stopping = false;                           // io thread only
  Batcher batcher;  // destroyed (joined) before io, so that its last callbacks post into a live context

  void accept();
  void begin_shutdown();
  nlohmann::json health() const {
    return {{"model", options.model},
            {"step", engine->run().step},
            {"sessions", open.load()},
            {"max_sessions", options.max_sessions},
            {"frames", batcher.frames()},
            {"batches", batcher.batches()},
            {"compute_s", batcher.busy_seconds()},
            {"arflow", ARFLOW_VERSION}};
  }
};

// One WebSocket connection: one Reactor. Reads a frame, hands it to the Batcher, writes its
// reaction and reads the next one; bad frames get {"error": ...} and the session goes on.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, ServerState& server) : ws_(std::move(socket)), server_(server) {}
  ~WsSession() {
    if (counted_) --server_.open;
  }

  void accept(http::request<http::string_body> request) {
    websocket::stream_base::timeout timeout{};
    timeout.handshake_timeout = std::chrono::seconds(10);
    timeout.idle_timeout = std::chrono::milliseconds(int64_t(server_.options.idle_timeout_s * 1000));
    timeout.keep_alive_pings = false;  // idle = no frames from the client, whatever it answers to pings
    ws_.set_option(timeout);
    ws_.read_message_max(size_t(server_.options.max_message_bytes));
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& r) { r.set(http::field::server, "arflow " ARFLOW_VERSION); }));
    const std::string target(request.target());
    const size_t q = target.find('?');
    query_ = q == std::string::npos ? "" : target.substr(q + 1);
    request_ = std::move(request);
    ws_.async_accept(request_, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  // Closes with 1001 (going away) once no reply is being written.
  void shut_down() { close_after_writes(websocket::close_code::going_away, "the server is stopping"); }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return;
    if (server_.stopping) return shut_down();
    if (server_.open.load() >= server_.options.max_sessions)
      return refuse(websocket::close_code::try_again_later, "the server has its " +
                                                                std::to_string(server_.options.max_sessions) +
                                                                " sessions open (--max-sessions); try again later");
    try {
      reactor_ = std::make_shared<Reactor>(server_.engine, session_options(query_, server_.options.session));
    } catch (const UserError& e) {
      return refuse(websocket::close_code::policy_error, e.what());
    }
    ++server_.open;
    counted_ = true;
    auto& all = server_.sessions;
    all.erase(std::remove_if(all.begin(), all.end(), [](const auto& w) { return w.expired(); }), all.end());
    all.push_back(weak_from_this());
    read();
  }

  // An {"error"} message, then a close with the same words: for a session that never starts.
  void refuse(websocket::close_code code, const std::string& message) {
    send(error_json(message), false);
    close_after_writes(code, message);
  }

  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec) return;  // closed, dropped, idle, or a message over the cap (Beast closes with 1009)
    const bool binary = ws_.got_binary();
    torch::Tensor frame;
    std::string error;
    try {
      frame = binary ? binary_frame() : parse_json_frame(beast::buffers_to_string(in_.data()));
    } catch (const UserError& e) {
      error = e.what();
    }
    in_.consume(in_.size());
    if (!error.empty()) {
      send(error_json(error), false);
      return read();
    }
    // The job holds the session: no read or write is pending on it until its reaction is back.
    asio::io_context& io = server_.io;
    server_.batcher.submit(
        reactor_, frame, [self = shared_from_this(), binary, &io](torch::Tensor reaction, std::string error) {
          asio::post(io, [self, binary, reaction, error] { self->on_reaction(reaction, error, binary); });
        });
  }

  torch::Tensor binary_frame() const {
    if (in_.size() != kFrameBytes)
      fail("frame", "a binary frame is " + std::to_string(kFrameBytes) + " bytes (168 float32), got " +
                        std::to_string(in_.size()));
    float values[kFrameFloats];
    asio::buffer_copy(asio::buffer(values, sizeof values), in_.data());
    return f32_frame(values);
  }

  void on_reaction(const torch::Tensor& reaction, const std::string& error, bool binary) {
    if (!error.empty())
      send(error_json(error), false);
    else
      send(binary ? f32_bytes(reaction) : json_frame(reaction), binary);
    read();
  }

  void send(std::string payload, bool binary) {
    if (closing_) return;
    if (replies_.size() >= kMaxQueuedReplies)
      return close_after_writes(websocket::close_code::policy_error, "the client does not read its replies");
    replies_.push_back({std::move(payload), binary});
    if (!writing_) write_next();
  }

  void write_next() {
    if (replies_.empty()) {
      writing_ = false;
      if (close_code_) close_now();
      return;
    }
    writing_ = true;
    ws_.binary(replies_.front().binary);
    ws_.async_write(asio::buffer(replies_.front().payload), [self = shared_from_this()](beast::error_code ec, size_t) {
      self->replies_.pop_front();
      if (ec) {
        self->replies_.clear();
        self->writing_ = false;
        return;
      }
      self->write_next();
    });
  }

  void close_after_writes(websocket::close_code code, const std::string& reason) {
    if (close_code_) return;
    close_code_ = code;
    close_reason_ = close_reason(reason);
    if (!writing_) close_now();
  }

  void close_now() {
    if (closing_) return;
    closing_ = true;
    ws_.async_close(websocket::close_reason(*close_code_, close_reason_),
                    [self = shared_from_this()](beast::error_code) {});
  }

  struct Reply {
    std::string payload;
    bool binary;
  };
  websocket::stream<beast::tcp_stream> ws_;
  ServerState& server_;
  beast::flat_buffer in_;
  http::request<http::string_body> request_;  // the upgrade, alive until the handshake ends
  std::string query_;
  std::shared_ptr<Reactor> reactor_;
  std::deque<Reply> replies_;
  bool writing_ = false, counted_ = false, closing_ = false;
  std::optional<websocket::close_code> close_code_;
  std::string close_reason_;
};

namespace {

// One HTTP connection (keep-alive): /health, /, POST /bvh; an upgrade at /stream becomes a WsSession.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, ServerState& server) : stream_(std::move(socket)), server_(server) {}

  void read() {
    parser_.emplace();
    parser_->body_limit(uint64_t(server_.options.max_bvh_bytes));
    stream_.expires_after(kHttpTimeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, size_t) { self->on_read(ec); });
  }

 private:
  using Response = http::response<http::string_body>;

  void on_read(beast::error_code ec) {
    if (ec == http::error::body_limit)
      return respond(reply(http::status::payload_too_large,
                           error_json("the body is over " + std::to_string(server_.options.max_bvh_bytes) + " bytes"),
                           "application/json", false));
    if (ec) return close();
    auto request = parser_->release();
    const std::string target(request.target());
    const std::string path = target.substr(0, target.find('?'));
    if (websocket::is_upgrade(request)) {
      if (path != "/stream")
        return respond(
            reply(http::status::not_found, error_json("WebSocket sessions are at /stream"), "application/json", false));
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), server_)->accept(std::move(request));
      return;
    }
    respond(route(request, path));
  }

  Response route(const http::request<http::string_body>& request, const std::string& path) {
    const bool keep = request.keep_alive();
    const auto method = request.method();
    if (path == "/health" && method == http::verb::get)
      return reply(http::status::ok, server_.health().dump() + "\n", "application/json", keep);
    if (path == "/" && method == http::verb::get)
      return reply(http::status::ok, server_.options.page, "text/html; charset=utf-8", keep);
    if (path == "/bvh" && method == http::verb::post) return bvh(request.body(), keep);
    if (path == "/stream")
      return reply(http::status::upgrade_required, error_json("/stream is a WebSocket (ws://host:port/stream?...)"),
                   "application/json", keep);
    if (path == "/health" || path == "/" || path == "/bvh")
      return reply(http::status::method_not_allowed, error_json("not a method of " + path), "application/json", keep);
    return reply(http::status::not_found, error_json("no such page: " + path + " (see /health, /, /stream, /bvh)"),
                 "application/json", keep);
  }

  // The page's dropped .bvh: its frames in the stream's layout, [T][56][3].
  Response bvh(const std::string& text, bool keep) {
    try {
      auto motion = parse_bvh(text, "the .bvh", server_.options.skeleton);
      auto person = motion.person.contiguous();  // [T,56,3]
      const float* p = person.data_ptr<float>();
      nlohmann::json frames = nlohmann::json::array();
      for (int64_t t = 0; t < person.size(0); ++t, p += kFrameFloats)
        frames.push_back(std::vector<float>(p, p + kFrameFloats));
      return reply(
          http::status::ok,
          nlohmann::json{{"frames", person.size(0)}, {"frame_time", motion.frame_time_s}, {"motion", frames}}.dump(),
          "application/json", keep);
    } catch (const UserError& e) {
      return reply(http::status::bad_request, error_json(e.what()), "application/json", keep);
    }
  }

  static Response reply(http::status status, std::string body, const char* type, bool keep) {
    Response r{status, 11};
    r.set(http::field::server, "arflow " ARFLOW_VERSION);
    r.set(http::field::content_type, type);
    r.set(http::field::cache_control, "no-store");
    r.keep_alive(keep);
    r.body() = std::move(body);
    r.prepare_payload();
    return r;
  }

  void respond(Response response) {
    auto r = std::make_shared<Response>(std::move(response));
    http::async_write(stream_, *r, [self = shared_from_this(), r](beast::error_code ec, size_t) {
      if (ec || r->need_eof()) return self->close();
      self->read();
    });
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  beast::tcp_stream stream_;
  ServerState& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

void ServerState::accept() {
  acceptor.async_accept(asio::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
    if (stopping) return;
    if (!ec) std::make_shared<HttpSession>(std::move(socket), *this)->read();
    accept();
  });
}

void ServerState::begin_shutdown() {
  if (stopping) return;
  stopping = true;
  beast::error_code ignored;
  acceptor.close(ignored);
  signals.cancel(ignored);
  for (auto& weak : sessions)
    if (auto session = weak.lock()) session->shut_down();
  sessions.clear();
  grace.expires_after(kShutdownGrace);
  grace.async_wait([this](beast::error_code) { io.stop(); });
}

Server::Server(std::shared_ptr<const StreamEngine> engine, ServeOptions options)
    : impl_(std::make_unique<ServerState>()) {
  impl_->engine = std::move(engine);
  impl_->options = std::move(options);
  const auto& o = impl_->options;
  if (o.max_sessions < 1) fail_field("max_sessions", "must be 1 or more, got " + std::to_string(o.max_sessions));
  if (o.max_message_bytes < int64_t(kFrameBytes))
    fail_field("max_message_bytes", "must be at least " + std::to_string(kFrameBytes) + " (one binary frame)");
  if (!(o.idle_timeout_s > 0)) fail_field("idle_timeout", "must be more than 0 seconds");
  if (o.port < 0 || o.port > 65535) fail_field("port", "must be 0 to 65535, got " + std::to_string(o.port));
  Reactor check(impl_->engine, o.session);  // the defaults themselves: UserError now, not at each connection
  beast::error_code ec;
  const auto address = asio::ip::make_address(o.host, ec);
  if (ec) fail_field("host", "'" + o.host + "' is not an IP address (e.g. 127.0.0.1, ::1, 0.0.0.0)");
  const tcp::endpoint at(address, uint16_t(o.port));
  auto& acceptor = impl_->acceptor;
  acceptor.open(at.protocol(), ec);
  if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(at, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) fail_field("port", "cannot listen on " + o.host + ":" + std::to_string(o.port) + ": " + ec.message());
}

Server::~Server() = default;

int Server::port() const { return impl_->acceptor.local_endpoint().port(); }

int64_t Server::sessions() const { return impl_->open.load(); }

void Server::run(bool stop_on_signals) {
  auto& impl = *impl_;
  if (stop_on_signals) {
    impl.signals.add(SIGINT);
    impl.signals.add(SIGTERM);
    impl.signals.async_wait([&impl](beast::error_code ec, int) {
      if (!ec) impl.begin_shutdown();
    });
  }
  impl.accept();
  impl.io.run();
  impl.batcher.stop();
}

void Server::stop() {
  asio::post(impl_->io, [impl = impl_.get()] { impl->begin_shutdown(); });
}

}  // namespace arflow
