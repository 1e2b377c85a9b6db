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
  int port = 8080, max_sessions = 64;
  int64_t max_message_bytes = 64 * 1024;
  double idle_timeout_s = 60;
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
  ServeOptions o;
  o.host = f.host == "localhost" ? "127.0.0.1" : f.host;
  o.port = f.port;
  o.max_sessions = f.max_sessions;
  o.max_message_bytes = f.max_message_bytes;
  o.idle_timeout_s = f.idle_timeout_s;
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
  if (!loopback(o.host))
    std::cerr << "arflow: warning: --host " << o.host
              << " serves every network this address reaches, with no authentication and no encryption "
                 "(docs/serving.md)\n";
  const std::string at =
      (o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host) + ":" + std::to_string(server.port());
  std::fprintf(stderr,
               "arflow: serving %s (%d Euler steps, %s) on http://%s/ : live page /, sessions ws://%s/stream, "
               "health /health; up to %d sessions; Ctrl-C or SIGTERM stops\n",
               f.model.c_str(), o.session.generate.steps, describe(o.session.generate.guidance).c_str(), at.c_str(),
               at.c_str(), o.max_sessions);
  std::fflush(stderr);
  server.run(true);
  std::cerr << "arflow: stopped\n";
}
#endif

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
      "code 1008 and the reason; a full server with 1013; a message over --max-message-bytes with 1009.");
  sub->add_option("--model", f->model, "run folder written by arflow train (an online model)")->required();
  sub->add_option("--host", f->host,
                  "address to listen on: 127.0.0.1 (this machine only), ::1, or e.g. 0.0.0.0 = every interface, "
                  "which anyone who can reach the machine may use (no authentication, no TLS)")
      ->capture_default_str();
  sub->add_option("--port", f->port, "TCP port (0 = a free one, printed on stderr)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  sub->add_option("--max-sessions", f->max_sessions,
                  "WebSocket sessions open at once; the next connection is closed with 1013 (try again later)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--max-message-bytes", f->max_message_bytes,
                  "the largest WebSocket message; a bigger one closes its session with 1009 (a JSON frame is about "
                  "2-4 KB, a binary one 672 bytes)")
      ->check(CLI::Range(int64_t(672), int64_t(1) << 30))
      ->capture_default_str();
  sub->add_option("--idle-timeout", f->idle_timeout_s, "seconds a session may send nothing before the server closes it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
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
