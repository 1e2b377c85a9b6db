#pragma once
// The library's one way to say something that is not an error (issue #54, item 3): a warning (the
// model was not trained for this input, a corrupt sequence skipped) or a note (training resumed,
// weights loaded). Nothing under src/ writes to stdout or stderr itself; it calls log_warning or
// log_info, and the program decides where the words go: the command line's default prints them
// to stderr as "arflow: warning: ..." and "arflow: ...", the Python module hands warnings to
// Python's `warnings` and notes to `logging` (logger "arflow"), and a caller may set its own sink.
// The progress bar (progress.h) and the server's access log are separate streams.
#include <functional>
#include <string>

namespace arflow {

enum class LogLevel { Info, Warning };

// Receives every note and warning, from whichever thread logs (a sink shared by threads guards
// itself). The message has no "arflow:" prefix and no newline.
using LogSink = std::function<void(LogLevel level, const std::string& message)>;

// Replaces the sink for the whole process; an empty sink restores the default (stderr).
void set_log_sink(LogSink sink);

void log_info(const std::string& message);
void log_warning(const std::string& message);

}  // namespace arflow
