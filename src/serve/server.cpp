// The reaction service's network side (serve.h): Boost.Beast HTTP and WebSocket on one Asio
// thread; the frames go to the Batcher's compute thread and their reactions come back here.
#include <algorithm>
#include <cctype>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <iostream>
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

constexpr int64_t kMaxRequestBody = 64 * 1024;  // any request's body but POST /bvh's
constexpr int kMaxBvhRequests = 2;              // POST /bvh bodies being read or parsed at once; more: 503
constexpr auto kAcceptBackoff = std::chrono::milliseconds(50);

// Client bytes may be any bytes: nlohmann's default dump throws on invalid UTF-8 (one GET /\xff
// ended the server). Invalid sequences become U+FFFD here, never an exception.
std::string json_dump(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string error_json(const std::string& message) { return json_dump(nlohmann::json{{"error", message}}); }

// `text` as valid UTF-8 (invalid bytes -> U+FFFD) with control characters as '?': for a close
// reason (RFC 6455 wants UTF-8) and for a log line (no terminal escapes from a client).
std::string printable(const std::string& text) {
  std::string out = nlohmann::json::parse(json_dump(text)).get<std::string>();
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return out;
}

// The close frame's reason: at most 123 bytes (RFC 6455 5.5), cut at a character boundary.
std::string close_reason(std::string text) {
  text = printable(text);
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
  // io thread only; before the context, whose destruction ends the sessions that count them.
  bool loopback = true;     // bound to a loopback address (the Host check's default)
  int http_open = 0;        // HTTP connections now
  int bvh_requests = 0;     // POST /bvh bodies being read or parsed now
  int64_t cache_bytes = 0;  // the open sessions' Reactor::cache_bytes together
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  asio::signal_set signals{io};
  asio::steady_timer grace{io};
  asio::steady_timer accept_backoff{io};
  std::vector<std::weak_ptr<WsSession>> sessions;  // io thread only: for the shutdown's closes
  bool stopping = false;                           // io thread only
  std::chrono::steady_clock::time_point last_accept_log{};
  Batcher batcher;              // destroyed (joined) before io, so that its last callbacks post into a live context
  asio::thread_pool parser{1};  // POST /bvh is parsed here, off the network thread; joined first

  void accept();
  void begin_shutdown();
  void log(const std::string& line) const {
    if (options.log)
      options.log(printable(line));
    else
      std::cerr << "arflow serve: " << printable(line) << std::endl;
  }
  // Why a request may not be served (HTTP 403), or "" (ServeOptions::allow_origins, allow_hosts).
  std::string refusal(const http::request_header<>& request) const;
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

// A handler's body: an exception (a bug, an allocation that failed) is logged and `drop` closes
// that connection alone; the server and every other session go on.
template <class Body, class Drop>
void guarded(const ServerState& server, const char* what, Body&& body, Drop&& drop) {
  try {
    body();
  } catch (const std::exception& e) {
    server.log(std::string(what) + " failed and was closed: " + e.what());
    drop();
  }
}

// One WebSocket connection: one Reactor. Reads a frame, hands it to the Batcher, writes its
// reaction and reads the next one; bad frames get {"error": ...} and the session goes on.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, ServerState& server)
      : ws_(std::move(socket)), server_(server), write_timer_(ws_.get_executor()) {}
  ~WsSession() {
    if (counted_) --server_.open;
    server_.cache_bytes -= cache_bytes_;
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
    ws_.async_accept(request_,
                     [self = shared_from_this()](beast::error_code ec) { self->guard([&] { self->on_accept(ec); }); });
  }

  // Closes with 1001 (going away) once no reply is being written.
  void shut_down() { close_after_writes(websocket::close_code::going_away, "the server is stopping"); }

 private:
  template <class F>
  void guard(F&& body) {
    guarded(server_, "a session", body, [this] { drop(); });
  }

  void drop() {  // the socket closed under whatever is pending: its handlers end with an error
    closing_ = true;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

  void on_accept(beast::error_code ec) {
    if (ec) return;
    if (server_.stopping) return shut_down();
    const ServeOptions& o = server_.options;
    if (server_.open.load() >= o.max_sessions)
      return refuse(websocket::close_code::try_again_later, "the server has its " + std::to_string(o.max_sessions) +
                                                                " sessions open (max_sessions); try again later");
    try {
      const StreamOptions options = session_options(query_, o.session);
      if (options.generate.steps > o.max_steps)
        fail_field("steps", "at most " + std::to_string(o.max_steps) + " on this server (max_steps), got " +
                                std::to_string(options.generate.steps));
      reactor_ = std::make_shared<Reactor>(server_.engine, options);
    } catch (const UserError& e) {
      return refuse(websocket::close_code::policy_error, e.what());
    }
    const int64_t bytes = reactor_->cache_bytes(), mib = 1 << 20;
    if (bytes > o.session_memory_bytes)
      return refuse(websocket::close_code::policy_error,
                    "steps x context need " + std::to_string(bytes / mib) + " MiB of caches, over this server's " +
                        std::to_string(o.session_memory_bytes / mib) + " MiB a session (session_memory)");
    if (server_.cache_bytes + bytes > o.memory_bytes)
      return refuse(websocket::close_code::try_again_later,
                    "the sessions open hold " + std::to_string(server_.cache_bytes / mib) +
                        " MiB of caches; this one's " + std::to_string(bytes / mib) + " would pass the server's " +
                        std::to_string(o.memory_bytes / mib) + " MiB (memory); try again later");
    cache_bytes_ = bytes;
    server_.cache_bytes += bytes;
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
    ws_.async_read(
        in_, [self = shared_from_this()](beast::error_code ec, size_t) { self->guard([&] { self->on_read(ec); }); });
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
    server_.batcher.submit(reactor_, frame,
                           [self = shared_from_this(), binary, &io](torch::Tensor reaction, std::string error) {
                             asio::post(io, [self, binary, reaction, error] {
                               self->guard([&] { self->on_reaction(reaction, error, binary); });
                             });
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
    // A client that stops reading (its window full) would hold the write, and so the session, for
    // ever: past --write-timeout the connection is closed.
    write_timer_.expires_after(std::chrono::milliseconds(int64_t(server_.options.write_timeout_s * 1000)));
    write_timer_.async_wait([weak = weak_from_this()](beast::error_code ec) {
      if (auto self = weak.lock(); self && !ec) self->on_write_timeout();
    });
    ws_.async_write(asio::buffer(replies_.front().payload), [self = shared_from_this()](beast::error_code ec, size_t) {
      self->write_timer_.cancel();
      self->replies_.pop_front();
      if (ec) {
        self->replies_.clear();
        self->writing_ = false;
        return;
      }
      self->guard([&] { self->write_next(); });
    });
  }

  void on_write_timeout() {
    server_.log("a session's client took no reply for " + std::to_string(server_.options.write_timeout_s) +
                " s (write_timeout): closed");
    drop();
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
  int64_t cache_bytes_ = 0;  // counted in server_.cache_bytes
  std::deque<Reply> replies_;
  asio::steady_timer write_timer_;
  bool writing_ = false, counted_ = false, closing_ = false;
  std::optional<websocket::close_code> close_code_;
  std::string close_reason_;
};

namespace {

// One HTTP connection (keep-alive): /health, /, POST /bvh; an upgrade at /stream becomes a WsSession.
// The header is read first: the Origin and Host checks and the body's cap come before any body.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, ServerState& server) : stream_(std::move(socket)), server_(server) {
    ++server_.http_open;
  }
  ~HttpSession() {
    --server_.http_open;
    release_bvh_slot();
  }

  void read() {
    parser_.emplace();
    parser_->body_limit(uint64_t(server_.options.max_bvh_bytes));
    stream_.expires_after(kHttpTimeout);
    http::async_read_header(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, size_t) {
      self->guard([&] { self->on_header(ec); });
    });
  }

 private:
  using Response = http::response<http::string_body>;

  template <class F>
  void guard(F&& body) {
    guarded(server_, "an HTTP connection", body, [this] {
      beast::error_code ignored;
      stream_.socket().close(ignored);
    });
  }

  Response json_reply(http::status status, const std::string& message, bool keep) const {
    return reply(status, error_json(message), "application/json", keep);
  }

  void on_header(beast::error_code ec) {
    if (ec == http::error::body_limit)
      return respond(json_reply(http::status::payload_too_large,
                                "the body is over " + std::to_string(server_.options.max_bvh_bytes) + " bytes", false));
    if (ec) return close();
    const auto& request = parser_->get();
    const std::string target(request.target());
    const std::string path = target.substr(0, target.find('?'));
    const std::string why = server_.refusal(request);
    if (!why.empty()) return respond(json_reply(http::status::forbidden, why, false));
    const bool bvh_post = path == "/bvh" && request.method() == http::verb::post;
    if (!bvh_post && (parser_->chunked() || parser_->content_length().value_or(0) > uint64_t(kMaxRequestBody)))
      return respond(json_reply(http::status::payload_too_large,
                                "only POST /bvh takes a body over " + std::to_string(kMaxRequestBody) + " bytes",
                                false));
    if (bvh_post) {
      if (server_.bvh_requests >= kMaxBvhRequests)
        return respond(json_reply(http::status::service_unavailable,
                                  std::to_string(kMaxBvhRequests) + " .bvh files are being read; try again", false));
      ++server_.bvh_requests;
      holds_bvh_slot_ = true;
    }
    if (parser_->is_done()) return on_message();
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, size_t) {
      self->guard([&] {
        if (ec == http::error::body_limit)
          return self->respond(self->json_reply(
              http::status::payload_too_large,
              "the body is over " + std::to_string(self->server_.options.max_bvh_bytes) + " bytes", false));
        if (ec) return self->close();
        self->on_message();
      });
    });
  }

  void on_message() {
    auto request = parser_->release();
    const std::string target(request.target());
    const std::string path = target.substr(0, target.find('?'));
    if (websocket::is_upgrade(request)) {
      if (path != "/stream")
        return respond(json_reply(http::status::not_found, "WebSocket sessions are at /stream", false));
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), server_)->accept(std::move(request));
      return;
    }
    if (path == "/bvh" && request.method() == http::verb::post) return parse_bvh_off_thread(request);
    respond(route(request, path));
  }

  Response route(const http::request<http::string_body>& request, const std::string& path) {
    const bool keep = request.keep_alive();
    const auto method = request.method();
    if (path == "/health" && method == http::verb::get)
      return reply(http::status::ok, json_dump(server_.health()) + "\n", "application/json", keep);
    if (path == "/" && method == http::verb::get)
      return reply(http::status::ok, server_.options.page, "text/html; charset=utf-8", keep);
    if (path == "/stream")
      return json_reply(http::status::upgrade_required, "/stream is a WebSocket (ws://host:port/stream?...)", keep);
    if (path == "/health" || path == "/" || path == "/bvh")
      return json_reply(http::status::method_not_allowed, "not a method of " + path, keep);
    return json_reply(http::status::not_found, "no such page: " + path + " (see /health, /, /stream, /bvh)", keep);
  }

  // The body is parsed on the server's parser thread; the reply comes back to this connection's
  // strand. The network thread meanwhile serves every session.
  void parse_bvh_off_thread(http::request<http::string_body>& request) {
    const bool keep = request.keep_alive();
    auto body = std::make_shared<std::string>(std::move(request.body()));
    stream_.expires_never();  // the parse's time is not the client's
    asio::post(server_.parser, [self = shared_from_this(), body, keep] {
      auto response = std::make_shared<Response>(self->bvh(*body, keep));
      body->clear();
      asio::post(self->stream_.get_executor(), [self, response] {
        self->guard([&] {
          self->release_bvh_slot();
          self->respond(std::move(*response));
        });
      });
    });
  }

  // The page's dropped .bvh: its frames in the stream's layout, [T][168] (parser thread).
  Response bvh(const std::string& text, bool keep) const {
    try {
      const auto motion = parse_bvh(text, "the .bvh", server_.options.skeleton, server_.options.max_bvh_frames);
      const auto person = motion.person.contiguous();  // [T,56,3]
      const float* p = person.data_ptr<float>();
      std::string frames = "[";
      char number[32];
      for (int64_t t = 0; t < person.size(0); ++t) {
        frames += t ? ",[" : "[";
        for (int i = 0; i < kFrameFloats; ++i, ++p) {
          std::snprintf(number, sizeof number, i ? ",%.9g" : "%.9g", double(*p));
          frames += number;
        }
        frames += "]";
      }
      frames += "]";
      char head[96];
      std::snprintf(head, sizeof head,
                    "{\"frames\":%lld,\"frame_time\":%.17g,\"motion\":", static_cast<long long>(person.size(0)),
                    motion.frame_time_s);
      return reply(http::status::ok, head + frames + "}", "application/json", keep);
    } catch (const UserError& e) {
      return json_reply(http::status::bad_request, e.what(), keep);
    } catch (const std::exception& e) {  // c10::Error or bad_alloc: ours to log, not the client's to read
      server_.log(std::string("POST /bvh failed: ") + e.what());
      return json_reply(http::status::internal_server_error, "the .bvh could not be read on this server", false);
    }
  }

  void release_bvh_slot() {
    if (holds_bvh_slot_) --server_.bvh_requests;
    holds_bvh_slot_ = false;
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
    release_bvh_slot();
    stream_.expires_after(kHttpTimeout);  // a client that does not read the reply is dropped too
    auto r = std::make_shared<Response>(std::move(response));
    http::async_write(stream_, *r, [self = shared_from_this(), r](beast::error_code ec, size_t) {
      if (ec || r->need_eof()) return self->close();
      self->guard([&] { self->read(); });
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
  bool holds_bvh_slot_ = false;
};

}  // namespace

namespace {

std::string lowercase(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A Host header's name: "127.0.0.1:8080" -> "127.0.0.1", "[::1]:80" -> "[::1]", lowercase.
std::string host_name(const std::string& host) {
  if (!host.empty() && host[0] == '[') return lowercase(host.substr(0, host.find(']') + 1));
  return lowercase(host.substr(0, host.find(':')));
}

bool listed(const std::vector<std::string>& list, const std::string& value) {
  for (const auto& item : list)
    if (item == "*" || lowercase(item) == value) return true;
  return false;
}

bool loopback_name(const std::string& name) {
  return name == "localhost" || name == "[::1]" || name.rfind("127.", 0) == 0;
}

}  // namespace

std::string ServerState::refusal(const http::request_header<>& request) const {
  const std::string host(request[http::field::host]);
  const std::string name = host_name(host);
  const bool host_ok =
      options.allow_hosts.empty() ? (!loopback || loopback_name(name)) : listed(options.allow_hosts, name);
  if (!host_ok)
    return "Host '" + host + "' is not a name of this server (allow_hosts" +
           (loopback ? "; bound to loopback, it answers localhost, 127.0.0.1 and [::1]" : "") + ")";
  if (request.find(http::field::origin) == request.end()) return "";  // a program, not a page
  const std::string origin = lowercase(std::string(request[http::field::origin]));
  if (origin == "http://" + lowercase(host) || listed(options.allow_origins, origin)) return "";
  return "Origin '" + origin + "' may not use this server (allow_origins; its own page is http://" + host + ")";
}

void ServerState::accept() {
  acceptor.async_accept(asio::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
    if (stopping) return;
    if (ec) {  // EMFILE, ENFILE, ENOBUFS: accept() at once would fail again at once, a busy loop
      const auto now = std::chrono::steady_clock::now();
      if (now - last_accept_log > std::chrono::seconds(10)) {
        log("cannot accept connections (" + ec.message() + "); retrying every 50 ms");
        last_accept_log = now;
      }
      accept_backoff.expires_after(kAcceptBackoff);
      accept_backoff.async_wait([this](beast::error_code e) {
        if (!e && !stopping) accept();
      });
      return;
    }
    if (http_open >= options.max_connections) {
      beast::error_code ignored;
      socket.close(ignored);  // at the cap: closed unread (--max-connections)
    } else {
      beast::error_code ignored;  // replies are small and wanted at once: no Nagle delay behind the last one
      socket.set_option(tcp::no_delay(true), ignored);
      std::make_shared<HttpSession>(std::move(socket), *this)->read();
    }
    accept();
  });
}

void ServerState::begin_shutdown() {
  if (stopping) return;
  stopping = true;
  beast::error_code ignored;
  acceptor.close(ignored);
  accept_backoff.cancel();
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
  if (o.max_bvh_frames < 1) fail_field("max_bvh_frames", "must be 1 or more");
  if (!(o.write_timeout_s > 0)) fail_field("write_timeout", "must be more than 0 seconds");
  if (o.max_connections < 1) fail_field("max_connections", "must be 1 or more");
  if (o.session.generate.steps > o.max_steps)
    fail_field("max_steps", "is " + std::to_string(o.max_steps) + ", below the sessions' default of " +
                                std::to_string(o.session.generate.steps) + " steps");
  Reactor check(impl_->engine, o.session);  // the defaults themselves: UserError now, not at each connection
  if (check.cache_bytes() > o.session_memory_bytes || check.cache_bytes() > o.memory_bytes)
    fail_field("session_memory", "a default session's caches (" + std::to_string(check.cache_bytes() >> 20) +
                                     " MiB) are over the per-session or the server's budget");
  beast::error_code ec;
  const auto address = asio::ip::make_address(o.host, ec);
  if (ec) fail_field("host", "'" + o.host + "' is not an IP address (e.g. 127.0.0.1, ::1, 0.0.0.0)");
  const tcp::endpoint at(address, uint16_t(o.port));
  impl_->loopback = address.is_loopback();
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
    if (stop_signal_held()) asio::post(impl.io, [&impl] { impl.begin_shutdown(); });  // sent while loading
  }
  impl.accept();
  while (true) {  // each handler guards its own connection; this is the last resort, never an exit
    try {
      impl.io.run();
      break;
    } catch (const std::exception& e) {
      impl.log(std::string("a handler failed outside its connection (serving on): ") + e.what());
    }
  }
  impl.parser.stop();  // a parse running finishes; the queued ones are dropped with their connections
  impl.parser.join();
  impl.batcher.stop();
}

// The CLI's own handler (install_interrupt_handler, from main's first line) is the one that holds
// them: a second handler installed here left a window (main's handler caught a SIGTERM sent before
// run_serve replaced it, and nobody read its flag: the server then served on, CI 2026-12-25).
void hold_stop_signals() { install_interrupt_handler(); }

bool stop_signal_held() { return interrupted(); }

void Server::stop() {
  asio::post(impl_->io, [impl = impl_.get()] { impl->begin_shutdown(); });
}

}  // namespace arflow
