#pragma once
// A progress bar on stderr: a redrawn bar with rate and ETA when stderr is a terminal, otherwise a
// plain line every `plain_every` steps (and at the end), so logs stay readable.
#include <chrono>
#include <cstdint>
#include <string>

namespace arflow {

// True once per terminal bar left mid-line (drawn with no newline since): the caller is about to
// write a line of its own to stderr and should start it with one (the default log sink does).
bool take_open_bar_line();

class Progress {
 public:
  Progress(std::string label, int64_t total, int64_t plain_every = 0);
  ~Progress();
  // Advances to `done` steps; `status` (e.g. "loss 0.123") is shown after the bar.
  void update(int64_t done, const std::string& status = "");
  void finish(const std::string& status = "");

 private:
  void draw(const std::string& status, bool final_line);
  std::string label_;
  int64_t total_;
  int64_t plain_every_;
  int64_t done_ = 0;
  int64_t last_plain_ = 0;
  bool tty_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace arflow
