#include "arflow/log.h"
#include "arflow/dataset.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <iostream>
#include <mutex>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "files.h"
#include "hdf5_probe.h"

#ifdef ARFLOW_WITH_HDF5
#include <H5Cpp.h>
#endif

namespace arflow {

using torch::indexing::Slice;

Flavour parse_flavour(const std::string& name) {
  if (name == "auto") return Flavour::Auto;
  if (name == "ntu") return Flavour::Ntu;
  if (name == "chi3d") return Flavour::Chi3d;
  if (name == "synth") return Flavour::Synth;
  fail_field("flavour", "unknown dataset flavour '" + name + "' (auto, ntu, chi3d, synth)");
}

const char* flavour_name(Flavour f) {
  switch (f) {
    case Flavour::Auto:
      return "auto";
    case Flavour::Ntu:
      return "ntu";
    case Flavour::Chi3d:
      return "chi3d";
    case Flavour::Synth:
      return "synth";
  }
  return "?";
}

const std::vector<std::string>& ntu_class_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    char buf[8];
    for (int a = 50; a <= 60; ++a) std::snprintf(buf, sizeof buf, "A%03d", a), n.push_back(buf);
    for (int a = 106; a <= 120; ++a) std::snprintf(buf, sizeof buf, "A%03d", a), n.push_back(buf);
    return n;
  }();
  return names;
}

const std::vector<std::string>& chi3d_class_names() {
  static const std::vector<std::string> names = {"Grab", "Handshake", "Hit",    "HoldingHands",
                                                 "Hug",  "Kick",      "Posing", "Push"};
  return names;
}

int label_from_key(const std::string& key, Flavour flavour, const std::vector<std::string>& classes,
                   const std::string& file) {
  const std::string where = file + "[" + key + "]";
  std::smatch m;
  switch (flavour) {
    case Flavour::Ntu: {
      // ReGenNet's feeder: i = key.rfind('A'); label = int(key[i+1:i+4]) - 1, in 0..25 (the released
      // keys carry A001..A026). The original NTU numbers A050-A060, A106-A120 are read as well.
      const auto i = key.rfind('A');
      auto digit = [&](size_t k) { return std::isdigit(static_cast<unsigned char>(key[k])) != 0; };
      if (i == std::string::npos || i + 4 > key.size() || !digit(i + 1) || !digit(i + 2) || !digit(i + 3))
        fail(where, "key has no NTU action label A<nnn> (ReGenNet: A001..A026)");
      const int a = std::stoi(key.substr(i + 1, 3));
      if (a >= 1 && a <= 26) return a - 1;
      if (a >= 50 && a <= 60) return a - 50;
      if (a >= 106 && a <= 120) return a - 106 + 11;
      fail(where, "NTU action A" + key.substr(i + 1, 3) +
                      " is not a two-person class (ReGenNet's A001..A026, or NTU's A050-A060, A106-A120)");
    }
    case Flavour::Chi3d: {
      // ReGenNet's feeder: label = int(key.split('_')[-1]), an integer 0..7. A class name after the
      // last '_' (Grab, ..., Push; optionally followed by a repetition number) is read as well.
      const auto underscore = key.rfind('_');
      const std::string tail = underscore == std::string::npos ? "" : key.substr(underscore + 1);
      if (!tail.empty() && std::all_of(tail.begin(), tail.end(), [](unsigned char c) { return std::isdigit(c); })) {
        const int c = tail.size() <= 2 ? std::stoi(tail) : 99;
        if (c <= 7) return c;
        fail(where, "Chi3D label " + tail + " is outside 0..7");
      }
      const auto& names = chi3d_class_names();
      for (size_t i = 0; i < names.size(); ++i)
        if (tail.rfind(names[i], 0) == 0 &&
            (tail.size() == names[i].size() || !std::isalpha(static_cast<unsigned char>(tail[names[i].size()]))))
          return static_cast<int>(i);
      fail(where, "key does not end in _<0..7> (ReGenNet's Chi3D labels) or _<Chi3D class name>");
    }
    case Flavour::Synth: {
      static const std::regex synth_key(R"(^N\d{6}A(\d{3})$)");
      if (!std::regex_search(key, m, synth_key)) fail(where, "key is not N<index:06d>A<class:03d>");
      const int c = std::stoi(m[1]);
      if (c < 1 || c > static_cast<int>(classes.size()))
        fail(where,
             "class " + std::to_string(c) + " is outside the file's " + std::to_string(classes.size()) + " classes");
      return c - 1;
    }
    case Flavour::Auto:
      break;
  }
  fail(where, "dataset flavour not resolved");
}

const RawSequence& find_sequence(const RawDataset& data, const std::string& key) {
  for (const auto& s : data.sequences)
    if (s.key == key) return s;
  fail(data.path, "no sequence with key '" + key + "'");
}

#ifdef ARFLOW_WITH_HDF5

namespace {

constexpr hsize_t kMaxSequenceFrames = 100000;
// All of a file's sequences together: 2M frames are 2.7 GB as float32 [T,56,6] (18 hours at 30 fps;
// ReGenNet's NTU120 set is under 1M), so a file of many capped sequences still cannot exhaust memory.
hsize_t max_total_frames = 2000000;  // set_hdf5_total_frames_cap

// Once per process, before our first HDF5 call: HDF5's error stack is not printed (we report its
// failures as one line).
struct QuietHdf5 {
  QuietHdf5() { H5::Exception::dontPrint(); }
};

void prepare_hdf5() { static const QuietHdf5 once; }

// One string, fixed or variable length, read with our own buffer (not HDF5's C++ string overload:
// it reads a variable-length string array into a single char*, so N > 1 elements would write N
// pointers over our stack, and a null variable-length string crashes it in strlen).
std::string read_string_attribute(const H5::Attribute& attr, const std::string& what) {
  constexpr size_t kMaxStringBytes = 1 << 20;  // class names as JSON: a few hundred bytes
  if (attr.getTypeClass() != H5T_STRING) fail(what, "must be one string, it is not a string");
  const hssize_t elements = attr.getSpace().getSimpleExtentNpoints();
  if (elements != 1) fail(what, "must be one string, it holds " + std::to_string(elements) + " elements");
  const H5::StrType type = attr.getStrType();
  if (type.isVariableStr()) {
    char* text = nullptr;
    attr.read(type, static_cast<void*>(&text));  // one element: one pointer, HDF5's allocation
    if (text == nullptr) fail(what, "must be one string, it is a null variable-length string");
    std::string value(text);
    H5free_memory(text);
    return value;
  }
  const size_t bytes = type.getSize();
  if (bytes > kMaxStringBytes)
    fail(what, "must be one string of at most 1 MB, it is " + std::to_string(bytes) + " bytes");
  std::string value(bytes, '\0');
  attr.read(type, static_cast<void*>(value.data()));  // one element of `bytes` bytes
  return value.substr(0, value.find('\0'));
}

// Chi3D when some key ends in _<integer 0..7> or _<Chi3D class name> and no key carries an NTU
// label (A<nnn> after the last 'A'), otherwise NTU.
Flavour detect_flavour(const std::vector<std::string>& keys, bool has_classes) {
  if (has_classes) return Flavour::Synth;
  auto parses = [](const std::string& key, Flavour f) {
    try {
      label_from_key(key, f, {}, "");
      return true;
    } catch (const UserError&) {
      return false;
    }
  };
  bool chi3d = false;
  for (const auto& key : keys) {
    if (parses(key, Flavour::Ntu)) return Flavour::Ntu;
    chi3d = chi3d || parses(key, Flavour::Chi3d);
  }
  return chi3d ? Flavour::Chi3d : Flavour::Ntu;
}

// One sequence's motion [T,56,6] float32: shape/dtype/finiteness checks; UserError naming `where`
// (file[key]). Without `with_motion` only the checks of the header run and the result is undefined.
torch::Tensor read_sequence(const H5::DataSet& ds, const std::string& where, bool with_motion) {
  if (ds.getTypeClass() != H5T_FLOAT) fail(where, "dtype is not floating point (expected float32 [T,56,6])");
  // HDF5 converts through a buffer of the file type's size per element: a corrupt header's
  // 4-GB "float" would be allocated before any value is read.
  const size_t element_bytes = ds.getFloatType().getSize();
  if (element_bytes != 2 && element_bytes != 4 && element_bytes != 8)
    fail(where, "floating-point dtype of " + std::to_string(element_bytes) +
                    " bytes (expected float32 [T,56,6]; float16 and float64 are converted)");
  H5::DataSpace space = ds.getSpace();
  const int rank = space.getSimpleExtentNdims();
  if (rank != 3) fail(where, "rank " + std::to_string(rank) + ", expected [T,56,6]");
  hsize_t dims[3];
  space.getSimpleExtentDims(dims);
  if (dims[1] != kNumRows || dims[2] != 6 || dims[0] == 0)
    fail(where, "shape [" + std::to_string(dims[0]) + "," + std::to_string(dims[1]) + "," + std::to_string(dims[2]) +
                    "], expected [T,56,6] with T >= 1");
  if (dims[0] > kMaxSequenceFrames)  // the header's claim, before allocating it
    fail(where, std::to_string(dims[0]) + " frames: more than " + std::to_string(kMaxSequenceFrames) +
                    " (55 minutes at 30 fps); a corrupt header?");
  // A compact or contiguous dataset must store every byte of its shape. HDF5 1.10.8 reads a compact
  // dataset whose data is shorter than its dataspace from a null buffer: a SEGV (found by fuzz_h5,
  // input kept in fuzz/regressions/h5/). Chunked data may be compressed, so it is not checked here.
  const H5D_layout_t layout = ds.getCreatePlist().getLayout();
  const hsize_t needed = dims[0] * dims[1] * dims[2] * element_bytes, stored = ds.getStorageSize();
  if ((layout == H5D_COMPACT || layout == H5D_CONTIGUOUS) && stored < needed)
    fail(where, "stores " + std::to_string(stored) + " bytes of the " + std::to_string(needed) +
                    " its shape needs (nothing written, or a truncated or corrupt file)");
  // A chunked dataset's chunks are allocated as they are written; one never written reads as the
  // fill value (zeros: a motion that looks real), so every chunk must be there.
  H5D_space_status_t allocation = H5D_SPACE_STATUS_ERROR;
  if (layout == H5D_CHUNKED &&
      (H5Dget_space_status(ds.getId(), &allocation) < 0 || allocation != H5D_SPACE_STATUS_ALLOCATED))
    fail(where, "is chunked and some of its chunks were never written (they would read as fill values)");
  if (!with_motion) return {};
  auto motion = torch::empty({static_cast<int64_t>(dims[0]), kNumRows, 6});
  ds.read(motion.data_ptr<float>(), H5::PredType::NATIVE_FLOAT);
  check_motion(motion, where);  // NaN/Inf
  return motion;
}

// A sequence's attributes that are one number (the role annotation: segment_frames, switch_k, ...),
// as doubles by name; the others (strings, arrays, numbers wider than 8 bytes) are skipped.
std::map<std::string, double> read_number_attributes(const H5::DataSet& ds) {
  std::map<std::string, double> numbers;
  for (int a = 0; a < ds.getNumAttrs(); ++a) {
    H5::Attribute attr = ds.openAttribute(static_cast<unsigned>(a));
    if (attr.getTypeClass() != H5T_FLOAT && attr.getTypeClass() != H5T_INTEGER) continue;
    if (attr.getSpace().getSimpleExtentNpoints() != 1) continue;  // read below into one double
    if (attr.getDataType().getSize() > 8)
      continue;  // no number of ours is wider (HDF5 would convert it in a buffer of that size)
    double value = 0;
    attr.read(H5::PredType::NATIVE_DOUBLE, &value);
    numbers[attr.getName()] = value;
  }
  return numbers;
}

// A --skip-bad warning, once per process: a command that reads the structure first (the class
// count) and then the data would otherwise print each skipped sequence twice.
void warn_skipping_once(const std::string& what) {
  static std::mutex mutex;
  static std::set<std::string> warned;
  std::lock_guard<std::mutex> lock(mutex);
  if (warned.insert(what).second) log_warning("skipping " + what);
}

// The file's sequences, or without `with_motion` only their headers and attributes (the metadata).
RawDataset read_hdf5(const std::string& path, Flavour flavour, bool skip_bad, bool with_motion) {
  RawDataset out{path, flavour, {}, {}};
  try {
    H5::H5File file(path, H5F_ACC_RDONLY);
    std::vector<std::string> keys;
    for (hsize_t i = 0; i < file.getNumObjs(); ++i)
      if (file.getObjTypeByIdx(i) == H5G_DATASET) keys.push_back(file.getObjnameByIdx(i));
    if (keys.empty()) fail(path, "holds no sequences (no datasets at the root)");
    std::sort(keys.begin(), keys.end());
    const bool has_classes = file.attrExists("classes");
    if (has_classes) {
      try {
        out.classes = nlohmann::json::parse(
                          read_string_attribute(file.openAttribute("classes"), path + ": root attribute 'classes'"))
                          .get<std::vector<std::string>>();
      } catch (const nlohmann::json::exception& e) {
        fail(path, std::string("root attribute 'classes' is not a JSON list of names: ") + e.what());
      }
    }
    if (out.flavour == Flavour::Auto) out.flavour = detect_flavour(keys, has_classes);
    if (out.flavour == Flavour::Ntu) out.classes = ntu_class_names();
    if (out.flavour == Flavour::Chi3d) out.classes = chi3d_class_names();
    if (out.flavour == Flavour::Synth && out.classes.empty())
      fail(path, "synth flavour needs the root attribute 'classes'");
    hsize_t total_frames = 0;
    for (const auto& key : keys) {
      const std::string where = path + "[" + key + "]";
      try {
        const H5::DataSet ds = file.openDataSet(key);  // opened once: the motion, then the attributes
        RawSequence seq{
            key, read_sequence(ds, where, with_motion), label_from_key(key, out.flavour, out.classes, path), {}};
        seq.attributes = read_number_attributes(ds);
        hsize_t dims[3];
        ds.getSpace().getSimpleExtentDims(dims);  // [T,56,6], checked by read_sequence
        total_frames += dims[0];
        out.sequences.push_back(std::move(seq));
      } catch (const UserError& e) {
        if (!skip_bad) throw;
        warn_skipping_once(e.what());
      }
      if (total_frames > max_total_frames)  // not skippable: the file as a whole is over the cap
        fail(path, "holds more than " + std::to_string(max_total_frames) + " frames in all (" +
                       std::to_string(out.sequences.size()) + " sequences read so far): split it into several files");
    }
  } catch (const H5::Exception& e) {
    fail(path, "corrupt HDF5 file (" + e.getDetailMsg() + ")");
  }
  if (out.sequences.empty()) fail(path, "no readable sequences");
  return out;
}

// Debian's HDF5 1.10.8 crashes on some corrupt files inside H5Fopen, before any check of ours can
// run (fuzz/regressions/h5/h5-accum-null-*). So the metadata is first walked in a forked child,
// which ends with 0 whatever it finds (its errors are found again below, in-process); a child that
// dies of a signal (or of a sanitizer's report, exit != 0) makes the file a UserError. Without
// fork, nothing is probed.
bool hdf5_probe = true;

void probe_in_child(const std::string& path, Flavour flavour) {
  if (!hdf5_probe) return;
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) return;
  if (pid == 0) {
    std::cerr.rdbuf(nullptr);  // no --skip-bad warnings from the child
    try {
      read_hdf5(path, flavour, true, false);
    } catch (...) {
    }
    _exit(0);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return;
  if (WIFSIGNALED(status))
    fail(path, "HDF5 crashed reading the file's structure (signal " + std::to_string(WTERMSIG(status)) +
                   "): it is corrupt in a way HDF5 " + std::to_string(H5_VERS_MAJOR) + "." +
                   std::to_string(H5_VERS_MINOR) + "." + std::to_string(H5_VERS_RELEASE) +
                   " does not survive (docs/reliability.md)");
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    fail(path,
         "HDF5 failed reading the file's structure (exit " + std::to_string(WEXITSTATUS(status)) + "): a corrupt file");
}

}  // namespace

void set_hdf5_probe(bool enabled) { hdf5_probe = enabled; }

void set_hdf5_total_frames_cap(uint64_t frames) { max_total_frames = frames; }

namespace {

RawDataset read_checked_hdf5(const std::string& path, Flavour flavour, bool skip_bad, bool with_motion) {
  prepare_hdf5();
  require_readable(path);
  if (!H5::H5File::isHdf5(path)) fail(path, "not an HDF5 file");
  probe_in_child(path, flavour);
  return read_hdf5(path, flavour, skip_bad, with_motion);
}

}  // namespace

RawDataset read_dataset(const std::string& path, Flavour flavour, bool skip_bad) {
  return read_checked_hdf5(path, flavour, skip_bad, true);
}

RawDataset read_dataset_structure(const std::string& path, Flavour flavour, bool skip_bad) {
  return read_checked_hdf5(path, flavour, skip_bad, false);
}

void write_dataset(const std::string& path, const std::vector<std::string>& classes,
                   const std::vector<RawSequence>& sequences) {
  prepare_hdf5();
  AtomicOutput out(path);
  try {
    H5::H5File file(out.temp_path(), H5F_ACC_TRUNC);
    if (!classes.empty()) {
      const std::string json = nlohmann::json(classes).dump();
      H5::StrType type(H5::PredType::C_S1, json.size());
      file.createAttribute("classes", type, H5::DataSpace(H5S_SCALAR)).write(type, json);
    }
    for (const auto& seq : sequences) {
      check_motion(seq.motion, path + "[" + seq.key + "]");
      auto motion = seq.motion.to(torch::kFloat32).contiguous();
      const hsize_t dims[3] = {static_cast<hsize_t>(motion.size(0)), kNumRows, 6};
      H5::DataSet ds = file.createDataSet(seq.key, H5::PredType::IEEE_F32LE, H5::DataSpace(3, dims));
      ds.write(motion.data_ptr<float>(), H5::PredType::NATIVE_FLOAT);
      for (const auto& [name, value] : seq.attributes)
        ds.createAttribute(name, H5::PredType::IEEE_F64LE, H5::DataSpace(H5S_SCALAR))
            .write(H5::PredType::NATIVE_DOUBLE, &value);
    }
    file.close();  // flushes; the destructor would swallow a full disk's error
  } catch (const H5::Exception& e) {
    fail(path, "cannot write HDF5 (" + e.getDetailMsg() + ")");
  }
  out.commit();
}

#else

RawDataset read_dataset(const std::string& path, Flavour, bool) {
  fail(path, "this arflow was built without HDF5 support (ARFLOW_WITH_HDF5=OFF)");
}
RawDataset read_dataset_structure(const std::string& path, Flavour flavour, bool skip_bad) {
  return read_dataset(path, flavour, skip_bad);
}
void set_hdf5_probe(bool) {}
void set_hdf5_total_frames_cap(uint64_t) {}
void write_dataset(const std::string& path, const std::vector<std::string>&, const std::vector<RawSequence>&) {
  fail(path, "this arflow was built without HDF5 support (ARFLOW_WITH_HDF5=OFF)");
}

#endif

}  // namespace arflow
