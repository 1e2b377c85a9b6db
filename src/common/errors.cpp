#include "arflow/errors.h"

#include <atomic>
#include <csignal>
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

}  // namespace arflow
