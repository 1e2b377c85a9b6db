#pragma once
// File helpers: whole-file reads with user-facing errors, and atomic output (write to a temporary
// name in the same folder, then rename), so that a crash or Ctrl-C never leaves a partial file.
#include <string>

namespace arflow {

// Reads the whole file; UserError "<path>: cannot open (...)" when it is missing or unreadable.
std::string read_file_bytes(const std::string& path);
// UserError "<path>: cannot open (...)" unless the file exists and can be read, "<path>: is a folder, not a
// file" for a folder.
void require_readable(const std::string& path);

// Whether `text` ends with `suffix` (file extensions: ends_with(path, ".bvh")).
bool ends_with(const std::string& text, const std::string& suffix);

// An output file under construction. Either append() the bytes, or let a library write the file
// temp_path() itself (and check its own close); commit() renames it onto the final path (atomic on
// POSIX). If the object dies uncommitted (exception, interrupt), the temporary is removed, so a
// failed write (a full disk) leaves the previous file as it was.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string final_path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& temp_path() const { return temp_path_; }
  const std::string& final_path() const { return final_path_; }
  // Appends to the temporary (created at the first call). Never throws, so that it can serve as a
  // library's write callback: the first error (ENOSPC, EIO) is kept and reported by commit(), and
  // later appends do nothing.
  void append(const void* data, size_t size) noexcept;
  // fsyncs and closes the temporary, then renames it. UserError "<final path>: cannot write (<why>)"
  // when an append, the fsync or the close failed.
  void commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  int fd_ = -1;
  int error_ = 0;  // errno of the first failed append
  bool committed_ = false;
};

// Removes the temporaries AtomicOutput left in `folder` when its process was killed (kill -9, power
// loss): "<name>.tmp-<pid>" whose pid no longer runs. Returns how many were removed.
int remove_stale_temporaries(const std::string& folder);

// write_file_atomic(path, bytes): AtomicOutput + one write.
void write_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace arflow
