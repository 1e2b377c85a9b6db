#pragma once
// One exception type for user errors (bad file, bad flag, bad value). The CLI prints its message
// as `arflow: error: <message>` and exits 2. Anything else that escapes is an internal error (exit 1).
#include <stdexcept>
#include <string>

namespace arflow {

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message) {}
};

// Thrown when Ctrl-C was pressed and a long computation noticed it (see interrupt.h).
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// Ends the process with `code`, printing "arflow: error: <message>" unless the message is empty: a
// data-parallel worker whose failure is reported once, by rank 0 or by the launcher, not by all.
class ExitWith : public std::runtime_error {
 public:
  ExitWith(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

// "<where>: <what>", the shape of every user-error message that concerns a file.
[[noreturn]] void fail(const std::string& where, const std::string& what);

// Ctrl-C handling: install_interrupt_handler() makes SIGINT/SIGTERM set a flag instead of killing
// the process; long loops call check_interrupted(), which throws Interrupted, so destructors run and
// temporary output files are removed. A second Ctrl-C exits at once.
void install_interrupt_handler();
bool interrupted();
void check_interrupted();

}  // namespace arflow
