#include "arflow/npz.h"

#include <filesystem>

#include "arflow/errors.h"
#include "arflow/npy.h"
#include "files.h"

#ifdef ARFLOW_WITH_NPZ
#include <zip.h>
#endif

namespace arflow {

#ifdef ARFLOW_WITH_NPZ

struct NpzReader::Zip {
  zip_t* handle = nullptr;
};

namespace {
std::string zip_error_text(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string text = zip_error_strerror(&error);
  zip_error_fini(&error);
  return text;
}
}  // namespace

NpzReader::NpzReader(const std::string& path) : path_(path), zip_(std::make_unique<Zip>()) {
  int code = 0;
  zip_->handle = zip_open(path.c_str(), ZIP_RDONLY, &code);
  if (zip_->handle == nullptr) {
    if (code == ZIP_ER_NOENT || code == ZIP_ER_OPEN) read_file_bytes(path);  // names the OS error
    fail(path, "not an .npz file (" + zip_error_text(code) + ")");
  }
}

NpzReader::~NpzReader() {
  if (zip_ && zip_->handle) zip_discard(zip_->handle);
}

std::vector<std::string> NpzReader::names() const {
  std::vector<std::string> out;
  const zip_int64_t n = zip_get_num_entries(zip_->handle, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* raw = zip_get_name(zip_->handle, i, 0);
    if (raw == nullptr) fail(path_, "corrupt archive (an entry has no name)");
    std::string name = raw;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".npy") == 0)
      out.push_back(name.substr(0, name.size() - 4));
  }
  return out;
}

bool NpzReader::contains(const std::string& name) const {
  return zip_name_locate(zip_->handle, (name + ".npy").c_str(), 0) >= 0;
}

torch::Tensor NpzReader::read(const std::string& name) const {
  const std::string where = path_ + "[" + name + "]";
  const zip_int64_t index = zip_name_locate(zip_->handle, (name + ".npy").c_str(), 0);
  if (index < 0) fail(where, "no such array in the archive");
  zip_stat_t stat;
  if (zip_stat_index(zip_->handle, index, 0, &stat) != 0 || !(stat.valid & ZIP_STAT_SIZE))
    fail(where, "cannot read the archive entry");
  // The entry's sizes come from the archive's headers: bound the uncompressed size before
  // allocating it. Deflate expands at most ~1032:1, and a stored entry not at all; the compressed
  // size is at most the file's (found by fuzz_npz: a header claiming gigabytes).
  const zip_uint64_t file_size = std::filesystem::file_size(path_);
  if (!(stat.valid & ZIP_STAT_COMP_SIZE) || stat.comp_size > file_size || stat.size > 1032 * stat.comp_size + 1024)
    fail(where, "corrupt archive entry (its sizes do not fit the file)");
  zip_file_t* file = zip_fopen_index(zip_->handle, index, 0);
  if (file == nullptr) fail(where, std::string("cannot open the archive entry: ") + zip_strerror(zip_->handle));
  std::string bytes(stat.size, '\0');
  const zip_int64_t got = zip_fread(file, bytes.data(), stat.size);
  zip_fclose(file);
  if (got < 0 || static_cast<zip_uint64_t>(got) != stat.size) fail(where, "corrupt archive entry");
  return parse_npy(bytes, where);
}

std::string zip_integrity_error(const std::string& path) {
  int code = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code);
  if (zip == nullptr) return zip_error_text(code);
  std::vector<char> buffer(1 << 20);
  std::string error;
  const zip_int64_t n = zip_get_num_entries(zip, 0);
  for (zip_int64_t i = 0; i < n && error.empty(); ++i) {
    zip_file_t* file = zip_fopen_index(zip, zip_uint64_t(i), 0);
    if (file == nullptr) {
      error = zip_strerror(zip);
      break;
    }
    zip_int64_t got = 0;
    while ((got = zip_fread(file, buffer.data(), buffer.size())) > 0) {
    }
    if (got < 0) error = zip_file_strerror(file);  // a CRC mismatch shows here, at the entry's end
    zip_fclose(file);
  }
  zip_discard(zip);
  return error;
}

void write_npz(const std::string& path, const NamedArrays& arrays, bool compress) {
  AtomicOutput out(path);
  int code = 0;
  zip_t* zip = zip_open(out.temp_path().c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (zip == nullptr) fail(path, "cannot create (" + zip_error_text(code) + ")");
  std::vector<std::string> buffers;  // must outlive zip_close
  buffers.reserve(arrays.size());
  for (const auto& [name, tensor] : arrays) {
    buffers.push_back(serialize_npy(tensor));
    const std::string& data = buffers.back();
    zip_source_t* source = zip_source_buffer(zip, data.data(), data.size(), 0);
    zip_int64_t index = source ? zip_file_add(zip, (name + ".npy").c_str(), source, ZIP_FL_OVERWRITE) : -1;
    if (index < 0) {
      if (source) zip_source_free(source);
      std::string why = zip_strerror(zip);
      zip_discard(zip);
      fail(path, "cannot add '" + name + "': " + why);
    }
    zip_set_file_compression(zip, index, compress ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
  }
  if (zip_close(zip) != 0) {
    std::string why = zip_strerror(zip);
    zip_discard(zip);
    fail(path, "cannot write: " + why);
  }
  out.commit();
}

#else  // built without libzip

struct NpzReader::Zip {};
NpzReader::NpzReader(const std::string& path) : path_(path) {
  fail(path, "this arflow was built without .npz support (ARFLOW_WITH_NPZ=OFF)");
}
NpzReader::~NpzReader() = default;
std::vector<std::string> NpzReader::names() const { return {}; }
bool NpzReader::contains(const std::string&) const { return false; }
torch::Tensor NpzReader::read(const std::string&) const { return {}; }
void write_npz(const std::string& path, const NamedArrays&, bool) {
  fail(path, "this arflow was built without .npz support (ARFLOW_WITH_NPZ=OFF)");
}

#endif

}  // namespace arflow
