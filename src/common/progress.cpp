#include "progress.h"

#include <atomic>
#include <cstdio>
#include <unistd.h>

namespace arflow {

namespace {
std::atomic<bool> open_bar_line{false};  // a terminal bar was drawn without a newline after it

std::string format_seconds(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}
}  // namespace

Progress::Progress(std::string label, int64_t total, int64_t plain_every)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      plain_every_(plain_every > 0 ? plain_every : (total_ >= 10 ? total_ / 10 : 1)),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

bool take_open_bar_line() { return open_bar_line.exchange(false); }

Progress::~Progress() {
  if (!finished_ && tty_ && done_ > 0 && take_open_bar_line()) std::fputc('\n', stderr);
}

void Progress::update(int64_t done, const std::string& status) {
  done_ = done;
  auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (now - last_draw_ > std::chrono::milliseconds(100) || done_ >= total_) {
      last_draw_ = now;
      draw(status, false);
    }
  } else if (done_ - last_plain_ >= plain_every_) {
    last_plain_ = done_;
    draw(status, true);
  }
}

void Progress::finish(const std::string& status) {
  if (finished_) return;
  finished_ = true;
  done_ = total_;
  if (!tty_ && last_plain_ == total_) return;  // the last plain line said it
  draw(status, true);
}

void Progress::draw(const std::string& status, bool final_line) {
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double fraction = double(done_) / double(total_);
  double rate = elapsed > 0 ? done_ / elapsed : 0;
  double eta = rate > 0 ? (total_ - done_) / rate : 0;
  char tail[160];
  std::snprintf(tail, sizeof tail, " %3.0f%% %lld/%lld %.1f/s elapsed %s eta %s", 100 * fraction, (long long)done_,
                (long long)total_, rate, format_seconds(elapsed).c_str(), format_seconds(eta).c_str());
  std::string line = label_;
  if (tty_) {
    const int width = 28;
    int filled = int(fraction * width);
    line += " [" + std::string(filled, '#') + std::string(width - filled, '.') + "]";
  }
  line += tail;
  if (!status.empty()) line += "  " + status;
  if (tty_) {
    const bool ends_line = final_line && finished_;
    std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), ends_line ? "\n" : "");
    open_bar_line = !ends_line;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace arflow
