#pragma once
// One exception type for user errors (bad file, bad option, bad value). The CLI prints its message
// as `arflow: error: <message>` and exits 2. Anything else that escapes is an internal error (exit 1).
#include <stdexcept>
#include <string>

namespace arflow {

// field(): the option the error is about, in the library's name ("roles", "lambda_foot"), or empty
// (a file's or a value's error). what() is "<field>: <detail>" then. The library never speaks in
// flags; the command line shows a field as its flag (--roles, --lambda-foot: tools/arflow/flags.h).
class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message) {}
  UserError(const std::string& field, const std::string& detail)
      : std::runtime_error(field + ": " + detail), field_(field), detail_(detail) {}
  const std::string& field() const { return field_; }
  const std::string& detail() const { return detail_; }  // what() without "<field>: "

 private:
  std::string field_, detail_;
};

// A UserError about a file or folder that does not exist ("<path>: cannot open (No such file or
// directory)"): the Python module raises FileNotFoundError for it, ValueError for other UserErrors.
class FileNotFound : public UserError {
 public:
  using UserError::UserError;
};

// Thrown when Ctrl-C was pressed and a long computation noticed it (check_interrupted, below).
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
// A UserError about the option `field` (the library's name of it: "roles", "lambda_foot").
[[noreturn]] void fail_field(const std::string& field, const std::string& what);

// Ctrl-C handling: install_interrupt_handler() makes SIGINT/SIGTERM set a flag instead of killing
// the process; long loops call check_interrupted(), which throws Interrupted, so destructors run and
// temporary output files are removed. A second Ctrl-C exits at once.
void install_interrupt_handler();
bool interrupted();
void check_interrupted();

// For a host that owns the process's signals (the Python module): while one is alive, SIGINT sets
// the flag check_interrupted reads (a second one does not exit). Scopes may overlap, on any
// threads: the first installs the handler and clears the flag, the last puts the previous SIGINT
// handler back and clears the flag.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

}  // namespace arflow
