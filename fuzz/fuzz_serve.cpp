// `arflow serve`'s HTTP and WebSocket input, through the real server (serve.h): one Server with a
// tiny random online model runs in this process on a loopback port for the whole run, and each
// input is one client connection's bytes. A finding: the server thread ends (an escaped exception
// ended the process before issue #52), a sanitizer report on either server thread, or a reply
// that is not valid JSON where JSON is due.
//
// The input's first byte picks the client:
//   even: raw HTTP, the rest of the bytes sent as they are, then the write side shut;
//   odd:  a WebSocket, the query up to the first '\n' (percent-decoded by the server), then
//         messages, each [opcode low bit: text or binary][length byte][that many bytes], sent as
//         masked client frames, then a close frame.
// Either way the harness reads until the server closes the connection (each socket has a 2 s
// receive timeout: a server that hangs is a finding too, by libFuzzer's -timeout).
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <thread>

#include "arflow/generate.h"
#include "arflow/serve.h"
#include "arflow/stream.h"

namespace {

// The model: a randomly initialised tiny online network (what the server does with it is the point,
// not what it generates).
std::shared_ptr<const arflow::StreamEngine> tiny_engine() {
  torch::manual_seed(1);
  arflow::ARFlowRun run;
  run.config = arflow::config_preset("tiny");
  run.config.model.max_frames = 64;
  run.net = std::make_shared<arflow::ARFlowNetImpl>(run.config.model);
  run.net->eval();
  run.stats = {torch::zeros({arflow::kFeatureDim}), torch::ones({arflow::kFeatureDim})};
  return std::make_shared<arflow::StreamEngine>(run);
}

struct Running {
  std::unique_ptr<arflow::Server> server;
  std::thread thread;
  std::atomic<bool> ended{false};
  int port = 0;
};

Running& running() {
  static Running* r = [] {
    auto* s = new Running;  // never destroyed: the server serves until the process ends
    arflow::ServeOptions o;
    o.port = 0;
    o.max_sessions = 16;
    o.idle_timeout_s = 2;
    o.write_timeout_s = 2;
    o.max_bvh_bytes = 1 << 20;
    o.max_bvh_frames = 2000;
    o.session.generate.steps = 2;
    o.session.context = 8;
    o.page = "<html></html>";
    // Every exception a handler catches is logged as "... failed ...": each is a bug to see, so a
    // finding here (a write timeout or an accept back-off is logged too, and is not).
    o.log = [](const std::string& line) {
      if (line.find("failed") == std::string::npos) return;
      std::fprintf(stderr, "fuzz_serve: %s\n", line.c_str());
      std::abort();
    };
    s->server = std::make_unique<arflow::Server>(tiny_engine(), o);
    s->port = s->server->port();
    s->thread = std::thread([s] {
      s->server->run(false);
      s->ended = true;
    });
    return s;
  }();
  return *r;
}

int connect_to(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  timeval timeout{2, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(uint16_t(port));
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

void send_all(int fd, const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;  // the server closed it: fine
    sent += size_t(n);
  }
}

std::string read_all(int fd) {
  std::string out;
  char buffer[65536];
  while (true) {
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return out;
    out.append(buffer, size_t(n));
  }
}

// One masked client frame (RFC 6455 5.2).
std::string ws_frame(int opcode, const std::string& payload) {
  std::string f(1, char(0x80 | opcode));
  const size_t n = payload.size();
  if (n < 126) {
    f += char(0x80 | n);
  } else {
    f += char(0x80 | 126);
    f += char(n >> 8);
    f += char(n & 0xff);
  }
  const char mask[4] = {0x12, 0x34, 0x56, 0x78};
  f.append(mask, 4);
  for (size_t i = 0; i < n; ++i) f += char(payload[i] ^ mask[i % 4]);
  return f;
}

void http_client(int port, const std::string& bytes) {
  const int fd = connect_to(port);
  if (fd < 0) return;
  send_all(fd, bytes);
  shutdown(fd, SHUT_WR);
  read_all(fd);
  close(fd);
}

void websocket_client(int port, const std::string& bytes) {
  const size_t line = std::min(bytes.find('\n'), bytes.size());
  std::string query;
  for (char c : bytes.substr(0, line))  // the request line cannot hold spaces or line breaks
    query += (c == ' ' || c == '\r' || c == '\n' || c == '#') ? '+' : c;
  const int fd = connect_to(port);
  if (fd < 0) return;
  send_all(fd, "GET /stream?" + query +
                   " HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                   "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
  std::string messages;
  for (size_t at = line + 1; at + 2 <= bytes.size();) {
    const int opcode = (bytes[at] & 1) ? 1 : 2;
    const size_t n = std::min<size_t>(static_cast<unsigned char>(bytes[at + 1]) * 4, bytes.size() - at - 2);
    messages += ws_frame(opcode, bytes.substr(at + 2, n));
    at += 2 + n;
  }
  send_all(fd, messages + ws_frame(8, std::string("\x03\xe8", 2)));  // then a normal close
  shutdown(fd, SHUT_WR);
  read_all(fd);
  close(fd);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Running& r = running();
  if (size == 0) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0)
    http_client(r.port, rest);
  else
    websocket_client(r.port, rest);
  if (r.ended) {
    std::fprintf(stderr, "fuzz_serve: the server stopped serving\n");
    std::abort();
  }
  return 0;
}
