#include "arflow/errors.h"

#include <atomic>
#include <csignal>
#include <mutex>
#include <unistd.h>

namespace arflow {

void fail(const std::string& where, const std::string& what) {
  throw UserError(where.empty() ? what : where + ": " + what);
}

void fail_field(const std::string& field, const std::string& what) { throw UserError(field, what); }

namespace {
std::atomic<int> g_interrupts{0};

void on_signal(int) {
  if (g_interrupts.fetch_add(1) >= 1) _exit(130);  // second Ctrl-C: leave now
}
void on_signal_in_scope(int) { g_interrupts.fetch_add(1); }
}  // namespace

void install_interrupt_handler() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupted() { return g_interrupts.load() > 0; }

void check_interrupted() {
  if (interrupted()) throw Interrupted();
}

namespace {
std::mutex g_scope_mutex;
int g_scopes = 0;                 // InterruptScopes alive
struct sigaction g_host_handler;  // the SIGINT handler before the first of them
}  // namespace

InterruptScope::InterruptScope() {
  std::lock_guard<std::mutex> lock(g_scope_mutex);
  if (g_scopes++ > 0) return;
  struct sigaction action {};
  action.sa_handler = on_signal_in_scope;
  sigemptyset(&action.sa_mask);
  g_interrupts = 0;
  sigaction(SIGINT, &action, &g_host_handler);
}

InterruptScope::~InterruptScope() {
  std::lock_guard<std::mutex> lock(g_scope_mutex);
  if (--g_scopes > 0) return;
  sigaction(SIGINT, &g_host_handler, nullptr);
  g_interrupts = 0;
}

}  // namespace arflow
