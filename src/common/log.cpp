#include "arflow/log.h"

#include <iostream>
#include <mutex>

#include "progress.h"  // take_open_bar_line

namespace arflow {
namespace {

std::mutex& sink_mutex() {
  static std::mutex m;
  return m;
}

LogSink& current_sink() {
  static LogSink sink;
  return sink;
}

// The sink is copied under the lock and called outside it, so that a sink which takes another lock
// (Python's GIL) cannot deadlock against a thread that holds that one and logs.
void emit(LogLevel level, const std::string& message) {
  LogSink sink;
  {
    std::lock_guard<std::mutex> lock(sink_mutex());
    sink = current_sink();
  }
  if (sink) return sink(level, message);
  static std::mutex stderr_mutex;  // whole lines, one at a time
  std::lock_guard<std::mutex> lock(stderr_mutex);
  if (take_open_bar_line()) std::cerr << "\n";  // below a terminal's progress bar, not on its line
  std::cerr << (level == LogLevel::Warning ? "arflow: warning: " : "arflow: ") << message << std::endl;
}

}  // namespace

void set_log_sink(LogSink sink) {
  std::lock_guard<std::mutex> lock(sink_mutex());
  current_sink() = std::move(sink);
}

void log_info(const std::string& message) { emit(LogLevel::Info, message); }
void log_warning(const std::string& message) { emit(LogLevel::Warning, message); }

}  // namespace arflow
