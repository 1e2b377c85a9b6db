#pragma once
// The reaction service (docs/serving.md): the streaming engine behind HTTP and WebSocket.
//   GET /health      200, one JSON line: model, step, sessions open
//   GET /            the live page (ServeOptions::page)
//   POST /bvh        a .bvh file's text -> {"frames": T, "frame_time": s, "motion": [T][56][3]} (the page's drop)
//   WS  /stream?...  one session (a Reactor) per connection: each actor frame in, its reaction frame out
// Sessions whose frames are waiting together go through Reactor::push_batch together, on one
// compute thread; the network runs on another, so a slow or vanished client delays no one else.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "arflow/skeleton.h"
#include "arflow/stream.h"

namespace arflow {

// Every cap below defends against a client (docs/serving.md, "Threat model"): the server trusts
// its model folder and nothing a client sends.
struct ServeOptions {
  std::string host = "127.0.0.1";         // the address to listen on; 0.0.0.0 = every interface
  int port = 8080;                        // 0 = a free port (Server::port() says which)
  int max_sessions = 64;                  // WebSocket sessions open at once; the next is refused (close 1013)
  int64_t max_message_bytes = 64 * 1024;  // a bigger WebSocket message closes its session (close 1009)
  int64_t max_bvh_bytes = 32 << 20;       // the largest POST /bvh body (HTTP 413 above)
  int64_t max_bvh_frames = 20000;         // the most frames a POST /bvh may declare (HTTP 413 above)
  double idle_timeout_s = 60;             // a session that sends nothing for this long is closed
  double write_timeout_s = 10;            // a reply not taken by the client in this long closes it
  int max_steps = 20;                     // a session's ?steps= above this is refused (close 1008)
  int64_t session_memory_bytes = int64_t(256) << 20;  // one session's caches (Reactor::cache_bytes), else 1008
  int64_t memory_bytes = int64_t(4) << 30;            // all sessions' caches together; the next is refused (1013)
  int max_connections = 128;  // HTTP connections at once (sessions not counted); more are closed
  // Origins (scheme://host[:port], as browsers send them) allowed besides the server's own and
  // requests without an Origin header (programs); "*" allows any. Checked on every request and upgrade (403).
  std::vector<std::string> allow_origins;
  // Host header names accepted (DNS rebinding): empty = the loopback names (localhost, 127.0.0.1,
  // [::1]) when bound to a loopback address, any name otherwise; "*" accepts any (403 otherwise).
  std::vector<std::string> allow_hosts;
  StreamOptions session;                          // each session's options before its URL's query (session_options)
  Skeleton skeleton = Skeleton::default_adult();  // for POST /bvh
  std::string model;                              // what /health names (the run folder)
  std::string page;                               // GET /'s HTML (live_page_html, render.h)
  // The server's log (a failed connection, a refused request's cause): one line each, from the
  // network thread. Null: standard error.
  std::function<void(const std::string&)> log;
};

// The options of one /stream session: `query` is the URL's query ("steps=5&guidance=re-guid&beta=0.001
// &seed=7&reverse=0&context=60", any subset, in any order) over `defaults`. UserError naming the
// parameter (its field) for an unknown parameter, a repeated one or a bad value.
StreamOptions session_options(const std::string& query, const StreamOptions& defaults);

// SIGINT and SIGTERM from now on are held for Server::run(true), which then stops at once: a signal
// sent while the model loads is not lost (a second one exits at once). The flag is
// install_interrupt_handler's (arflow/errors.h): one a CLI installed earlier counts too.
// stop_signal_held(): whether one has come.
void hold_stop_signals();
bool stop_signal_held();

struct ServerState;  // the network and the sessions (src/serve/server.cpp)

class Server {
 public:
  // Binds host:port at once; UserError ("host" / "port") when the address cannot be had.
  Server(std::shared_ptr<const StreamEngine> engine, ServeOptions options);
  ~Server();
  int port() const;  // the bound port
  // Serves until stop(), or with stop_on_signals until SIGINT / SIGTERM: the sessions are sent a
  // close (1001, going away) and run() returns within a second.
  void run(bool stop_on_signals);
  void stop();               // from any thread
  int64_t sessions() const;  // open now

 private:
  std::unique_ptr<ServerState> impl_;
};

}  // namespace arflow
