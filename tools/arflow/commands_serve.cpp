// arflow serve: the streaming engine over HTTP and WebSocket, with the live page (serve.h,
// docs/serving.md).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "arflow/checkpoint.h"
#include "arflow/errors.h"
#include "arflow/motion_file.h"
#include "arflow/render.h"
#include "arflow/stream.h"
#include "commands.h"
#include "flags.h"
#ifdef ARFLOW_WITH_SERVE
#include "arflow/serve.h"
#endif
#ifdef ARFLOW_WITH_SYNTH
#include "synth.h"
#endif

namespace arflow::cli {

namespace {

struct ServeFlags : SessionFlags {
  std::string host = "127.0.0.1";
  std::vector<std::string> actors;
  int port = 8080, max_sessions = 64, max_steps = 20, max_connections = 128;
  int64_t max_message_bytes = 64 * 1024, max_bvh_bytes = 32 << 20, max_bvh_frames = 20000;
  int64_t session_memory_mb = 256, memory_mb = 4096;
  double idle_timeout_s = 60, write_timeout_s = 10;
  std::vector<std::string> allow_origins, allow_hosts;
};

// The page's actors: the known person of each --actors file, else one synthetic benchmark scene of
// each class (the actors the model was trained against), 150 frames each.
std::vector<LiveActor> page_actors(const ServeFlags& f, const Skeleton& skeleton) {
  std::vector<LiveActor> actors;
  for (const auto& path : f.actors) {
    auto motion = read_motion_file(path, skeleton).data;  // [T,56,6] or [T,56,3]
    const int64_t from = motion.size(-1) == 6 && f.reverse ? 3 : 0;
    actors.push_back({std::filesystem::path(path).filename().string(), motion.narrow(-1, from, 3).contiguous()});
  }
#ifdef ARFLOW_WITH_SYNTH
  if (f.actors.empty()) {
    SynthOptions o;
    o.frames = 150;
    const auto& names = synth_class_names();
    for (int c = 0; c < int(names.size()); ++c)
      actors.push_back({"benchmark: " + names[size_t(c)],
                        synth_sequence(c, 1000 + uint64_t(c), o).motion.narrow(-1, f.reverse ? 3 : 0, 3).contiguous()});
  }
#endif
  return actors;
}

#ifdef ARFLOW_WITH_SERVE
bool loopback(const std::string& host) { return host == "127.0.0.1" || host == "::1" || host == "localhost"; }

void run_serve(const ServeFlags& f) {
  hold_stop_signals();  // Ctrl-C or SIGTERM while the model loads: stop, not die
  ServeOptions o;
  o.host = f.host == "localhost" ? "127.0.0.1" : f.host;
  o.port = f.port;
  o.max_sessions = f.max_sessions;
  o.max_message_bytes = f.max_message_bytes;
  o.max_bvh_bytes = f.max_bvh_bytes;
  o.max_bvh_frames = f.max_bvh_frames;
  o.idle_timeout_s = f.idle_timeout_s;
  o.write_timeout_s = f.write_timeout_s;
  o.max_steps = f.max_steps;
  o.session_memory_bytes = f.session_memory_mb << 20;
  o.memory_bytes = f.memory_mb << 20;
  o.max_connections = f.max_connections;
  o.allow_origins = f.allow_origins;
  o.allow_hosts = f.allow_hosts;
  o.log = [](const std::string& line) { std::cerr << "arflow: serve: " << line << std::endl; };
  o.model = f.model;
  auto engine = load_session_engine(f, o.session);
  o.skeleton = o.session.generate.skeleton;
  LivePageSettings page;
  page.title = "arflow serve: " + std::filesystem::path(f.model).filename().string();
  page.steps = o.session.generate.steps;
  page.re_guid = o.session.generate.guidance.kind == GuidanceKind::ReGuid;
  page.beta = o.session.generate.guidance.beta;
  o.page = live_page_html(page_actors(f, o.skeleton), o.skeleton, page);
  Server server(engine, o);
  if (stop_signal_held()) {
    std::cerr << "arflow: stopped before serving (a signal came while the model loaded)\n";
    return;
  }
  if (!loopback(o.host))
    std::cerr << "arflow: warning: --host " << o.host
              << " serves every network this address reaches, with no authentication and no encryption "
                 "(docs/serving.md)\n";
  const std::string at =
      (o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host) + ":" + std::to_string(server.port());
  std::fprintf(stderr,
               "arflow: serving %s (%d Euler steps, %s) on http://%s/ : live page /, sessions ws://%s/stream, "
               "health /health; up to %d sessions; Ctrl-C or SIGTERM stops\n",
               f.model.c_str(), o.session.generate.steps, describe_sampling(o.session.generate).c_str(), at.c_str(),
               at.c_str(), o.max_sessions);
  std::fflush(stderr);
  server.run(true);
  std::cerr << "arflow: stopped\n";
}
#endif

// A numeric flag with its range, its default shown in --help.
template <class T, class Bound>
void add_bounded(CLI::App* sub, const std::string& flag, T& value, const std::string& help, Bound lo, Bound hi) {
  sub->add_option(flag, value, help)->check(CLI::Range(lo, hi))->capture_default_str();
}

}  // namespace

void register_serve_commands(CLI::App& app, Commands& commands) {
  auto f = std::make_shared<ServeFlags>();
  auto* sub = app.add_subcommand("serve",
                                 "The reaction service: arflow stream over WebSocket (one session per connection), "
                                 "with a live page to watch a partner react");
  sub->footer(
      "Endpoints (docs/serving.md): GET / the live page; GET /health one JSON line (model, step, sessions); "
      "WS /stream?steps=5&guidance=re-guid&beta=0.001&seed=S&reverse=0&context=N&fade=F, each parameter "
      "optional over this command's flags. Each message is one frame of the known person: text as a line of arflow "
      "stream --format jsonl, or binary as 168 little-endian float32; the reply is the partner's frame in the same "
      "form, or {\"error\": ...} for a bad frame (the session goes on). A bad parameter closes the connection with "
      "code 1008 and the reason; a full server with 1013; a message over --max-message-bytes with 1009. "
      "A request from a page of another origin, or naming another host, gets 403 (--allow-origin, --allow-host); "
      "the caps and what each defends are in docs/serving.md (Threat model).");
  sub->add_option("--model", f->model, "run folder written by arflow train (an online model)")->required();
  sub->add_option("--host", f->host,
                  "address to listen on: 127.0.0.1 (this machine only), ::1, or e.g. 0.0.0.0 = every interface, "
                  "which anyone who can reach the machine may use (no authentication, no TLS)")
      ->capture_default_str();
  add_bounded(sub, "--port", f->port, "TCP port (0 = a free one, printed on stderr)", 0, 65535);
  add_bounded(sub, "--max-sessions", f->max_sessions,
              "WebSocket sessions open at once; the next connection is closed with 1013 (try again later)", 1, 100000);
  add_bounded(sub, "--max-message-bytes", f->max_message_bytes,
              "the largest WebSocket message; a bigger one closes its session with 1009 (a JSON frame is about "
              "2-4 KB, a binary one 672 bytes)",
              int64_t(672), int64_t(1) << 30);
  sub->add_option("--idle-timeout", f->idle_timeout_s, "seconds a session may send nothing before the server closes it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--write-timeout", f->write_timeout_s,
                  "seconds a reply may wait for a client that does not read it before the server closes the connection")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_bounded(sub, "--max-steps", f->max_steps,
              "the most Euler steps a session may ask for (?steps=): each step is one pass of the network per "
              "frame on the one compute thread; more is refused with 1008",
              1, 1000);
  add_bounded(sub, "--session-memory-mb", f->session_memory_mb,
              "the most MiB of key/value caches one session may need (steps x context, docs/serving.md); more is "
              "refused with 1008",
              int64_t(1), int64_t(1) << 20);
  add_bounded(sub, "--memory-mb", f->memory_mb,
              "the most MiB of key/value caches all sessions together may need; a session past it is refused with "
              "1013 (try again later)",
              int64_t(1), int64_t(1) << 24);
  add_bounded(sub, "--max-bvh-bytes", f->max_bvh_bytes, "the largest POST /bvh body (HTTP 413 above)", int64_t(1),
              int64_t(1) << 30);
  add_bounded(sub, "--max-bvh-frames", f->max_bvh_frames,
              "the most frames a POST /bvh file may declare (HTTP 400 above; 20000 is 11 minutes at 30 fps)",
              int64_t(1), int64_t(1) << 24);
  add_bounded(sub, "--max-connections", f->max_connections,
              "HTTP connections open at once (WebSocket sessions are counted by --max-sessions); more are "
              "closed unread",
              1, 100000);
  sub->add_option("--allow-origin", f->allow_origins,
                  "web origins (e.g. http://localhost:3000) whose pages may use this server, besides its own page "
                  "and programs that send no Origin; * allows any page on the web. Others get 403");
  sub->add_option("--allow-host", f->allow_hosts,
                  "Host header names this server answers to (defends against DNS rebinding); default: localhost, "
                  "127.0.0.1 and [::1] when --host is a loopback address, any name otherwise; * allows any");
  sub->add_option("--actors", f->actors,
                  "motion files whose known person the live page offers (default: one synthetic benchmark scene of "
                  "each class)");
  add_sampling_flags(sub, f->sampling);
  sub->add_option("--context", f->context,
                  "frames of history each session keeps (0 = the training clip length); a session's ?context= "
                  "overrides it")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--fade", f->fade, "frames of crossfade before each slide, as arflow stream's (?fade= overrides)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--label", f->label, "action label (0-based) for label-conditioned models");
  sub->add_flag("--reverse", f->reverse,
                "sessions get the reactor and generate the actor, unless their ?reverse=0 says otherwise");
  add_device_flag(sub, f->device);
  add_seed_flag(sub, f->seed, "each session's seed for --beta, unless its ?seed= gives one");
  add_smplx_flag(sub, f->smplx, "for the FK of guidance, the live page and /bvh");
  commands.push_back({sub, [f] {
#ifdef ARFLOW_WITH_SERVE
                        run_serve(*f);
#else
                        fail("serve", "this arflow was built without ARFLOW_WITH_SERVE (Boost.Beast, libboost-dev)");
#endif
                      }});
}

}  // namespace arflow::cli
