#include "files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "arflow/errors.h"

namespace arflow {

namespace {
// "<path>: cannot open (<why>)"; FileNotFound when the file or a folder on its path does not exist.
[[noreturn]] void fail_open(const std::string& path, int error) {
  const std::string message = (path.empty() ? "" : path + ": ") + "cannot open (" + std::strerror(error) + ")";
  if (error == ENOENT || error == ENOTDIR) throw FileNotFound(message);
  throw UserError(message);
}
}  // namespace

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_open(path, errno);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) fail(path, "read error");
  return buffer.str();
}

void require_readable(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_open(path, errno);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))  // opens on Linux, then fails at the first read
    fail(path, "is a folder, not a file");
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

AtomicOutput::AtomicOutput(std::string final_path)
    : final_path_(std::move(final_path)), temp_path_(final_path_ + ".tmp-" + std::to_string(::getpid())) {}

AtomicOutput::~AtomicOutput() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) std::remove(temp_path_.c_str());
}

void AtomicOutput::append(const void* data, size_t size) noexcept {
  if (error_ != 0) return;
  if (fd_ < 0) fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    error_ = errno;
    return;
  }
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = n < 0 ? errno : EIO;
      return;
    }
    p += n;
    size -= static_cast<size_t>(n);
  }
}

void AtomicOutput::commit() {
  auto cannot_write = [this](int error) {
    fail(final_path_, std::string("cannot write (") + std::strerror(error) + ")");
  };
  if (error_ != 0) cannot_write(error_);
  // Appended: our descriptor. Written by a library: reopened, so fsync reports its write-back errors.
  int fd = fd_ >= 0 ? fd_ : ::open(temp_path_.c_str(), O_RDONLY | O_CLOEXEC);
  fd_ = -1;
  if (fd < 0) fail(final_path_, "output was not written");
  // The usual permissions of a new file, whatever wrote the temp (giflib creates it 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  int error = ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS ? errno : 0;  // EINVAL: a file system without fsync
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) cannot_write(error);
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) cannot_write(errno);
  committed_ = true;
}

int remove_stale_temporaries(const std::string& folder) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".tmp-");
    if (at == std::string::npos || !entry.is_regular_file(ec)) continue;
    const std::string digits = name.substr(at + 5);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;  // its writer may still be at work
    if (std::filesystem::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  AtomicOutput out(path);
  out.append(bytes.data(), bytes.size());
  out.commit();
}

}  // namespace arflow
