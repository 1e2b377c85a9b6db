#include "arflow/dataset.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <iostream>
#include <mutex>
#include <numeric>
#include <random>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "arflow/errors.h"
#include "arflow/files.h"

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
  if (warned.insert(what).second) std::cerr << "arflow: warning: skipping " << what << "\n";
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
    for (const auto& key : keys) {
      const std::string where = path + "[" + key + "]";
      try {
        const H5::DataSet ds = file.openDataSet(key);  // opened once: the motion, then the attributes
        RawSequence seq{
            key, read_sequence(ds, where, with_motion), label_from_key(key, out.flavour, out.classes, path), {}};
        seq.attributes = read_number_attributes(ds);
        out.sequences.push_back(std::move(seq));
      } catch (const UserError& e) {
        if (!skip_bad) throw;
        warn_skipping_once(e.what());
      }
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
void write_dataset(const std::string& path, const std::vector<std::string>&, const std::vector<RawSequence>&) {
  fail(path, "this arflow was built without HDF5 support (ARFLOW_WITH_HDF5=OFF)");
}

#endif

// ---------------------------------------------------------------- training examples

namespace {
// Both persons' world features (the zero clip frame): [T,56,6] each.
std::pair<torch::Tensor, torch::Tensor> world_features(const torch::Tensor& pair) {
  auto zero = torch::zeros({kClipFrameDim});
  return {person_to_features(pair.narrow(-1, 0, 3), zero), person_to_features(pair.narrow(-1, 3, 3), zero)};
}

}  // namespace

uint64_t mix_seeds(uint64_t a, uint64_t b) {
  uint64_t x = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL + (a << 6) + (a >> 2));
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

MotionDataset::MotionDataset(const RawDataset& raw) : classes_(raw.classes) {
  for (const auto& seq : raw.sequences) {
    auto [a, r] = world_features(seq.motion);
    actor_.push_back(a);
    reactor_.push_back(r);
    labels_.push_back(seq.label);
  }
}

MotionDataset::Clip MotionDataset::clip(int64_t index, int64_t start, int64_t frames, bool swap_roles,
                                        bool origin_from_x1) const {
  const auto& first = swap_roles ? reactor_[index] : actor_[index];
  const auto& second = swap_roles ? actor_[index] : reactor_[index];
  const int64_t T = first.size(0);
  start = std::clamp<int64_t>(start, 0, std::max<int64_t>(T - 1, 0));
  const int64_t length = std::min(frames, T - start);
  auto take = [&](const torch::Tensor& x) {
    auto part = x.narrow(0, start, length);
    if (length < frames)
      part = torch::cat({part, part.narrow(0, length - 1, 1).expand({frames - length, kNumRows, 6})});
    return part.clone();
  };
  auto x_0 = take(first), x_1 = take(second);
  auto frame = clip_frame_of_features(origin_from_x1 ? x_1 : x_0);  // [4]
  x_0 = features_to_clip_frame(x_0, frame);
  x_1 = features_to_clip_frame(x_1, frame);
  return {x_0.reshape({frames, kFeatureDim}), x_1.reshape({frames, kFeatureDim}), frame, length};
}

FeatureStats training_clip_stats(const MotionDataset& data, LoaderOptions options) {
  options.prefetch = 0;
  BatchLoader loader(data, options);
  auto sum = torch::zeros({kFeatureDim}, torch::kFloat64), square = torch::zeros({kFeatureDim}, torch::kFloat64);
  double frames = 0;
  const int64_t n = data.size(), B = options.batch_size;
  for (int64_t b = 0; b < loader.batches_per_epoch(); ++b) {
    Batch batch = loader.next();
    // Rows past the epoch's n items (the last batch wraps into the next epoch) are left out.
    auto in_epoch = (torch::arange(B) + b * B < n).to(torch::kFloat64).reshape({B, 1, 1});
    auto m = batch.mask.to(torch::kFloat64).unsqueeze(-1) * in_epoch;  // [B,T,1]
    for (const auto* x : {&batch.x_0, &batch.x_1}) {
      auto x64 = x->to(torch::kFloat64) * m;
      sum += x64.sum(std::vector<int64_t>{0, 1});
      square += (x64 * x64).sum(std::vector<int64_t>{0, 1});
    }
    frames += 2 * m.sum().item<double>();
  }
  auto mean = sum / frames;
  auto std = (square / frames - mean * mean).clamp_min(0).sqrt() * std::sqrt(frames / std::max(frames - 1, 1.0));
  std.masked_fill_(std < kConstantStd, 1);
  auto padded = torch::zeros({kNumRows, 6}, torch::kBool);
  padded[kTranslationRow].narrow(0, 3, 3).fill_(true);
  padded = padded.reshape({kFeatureDim});
  mean.masked_fill_(padded, 0);
  std.masked_fill_(padded, 1);
  return {mean.to(torch::kFloat32), std.to(torch::kFloat32)};
}

BatchLoader::BatchLoader(const MotionDataset& data, LoaderOptions options, int64_t first_batch)
    : data_(data), options_(options), next_batch_(first_batch) {
  if (data_.size() == 0) fail("loader", "empty dataset");
  if (options_.batch_size < 1) fail("loader", "batch size must be >= 1");
  if (options_.shards < 1 || options_.shard < 0 || options_.shard >= options_.shards)
    fail("loader", "shard " + std::to_string(options_.shard) + " of " + std::to_string(options_.shards));
  if (options_.batch_size % options_.shards != 0)
    fail_field("batch", "the batch of " + std::to_string(options_.batch_size) + " cannot be split evenly over " +
                            std::to_string(options_.shards) + " processes (give a multiple of the process count)");
  if (options_.prefetch > 0) worker_ = std::thread([this] { produce(); });
}

BatchLoader::~BatchLoader() {
  stop_ = true;
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

int64_t BatchLoader::batches_per_epoch() const {
  return (data_.size() + options_.batch_size - 1) / options_.batch_size;
}

Batch BatchLoader::make(int64_t b) const {
  const int64_t n = data_.size(), B = options_.batch_size, F = options_.clip_frames;
  const int64_t local = B / options_.shards, first = options_.shard * local;
  std::vector<torch::Tensor> x0(local), x1(local), frames(local);
  auto labels = torch::empty({local}, torch::kLong), lengths = torch::empty({local}, torch::kLong);
  auto seeds = torch::empty({local}, torch::kLong);
  auto mask = torch::zeros({local, F}, torch::kBool);
  int64_t global_frames = 0, local_frames = 0;
  // Sample i of batch b is item (b*B + i) of the endless stream of epoch permutations. Every shard
  // walks the whole global batch (cheap: indices and lengths) and builds its own samples.
  std::vector<int64_t> perm;
  int64_t perm_epoch = -1;
  for (int64_t i = 0; i < B; ++i) {
    const int64_t item = b * B + i, epoch = item / n;
    if (epoch != perm_epoch) {
      perm.resize(n);
      std::iota(perm.begin(), perm.end(), 0);
      if (options_.shuffle) {
        std::mt19937_64 rng(mix_seeds(options_.seed, static_cast<uint64_t>(epoch)));
        for (int64_t k = n - 1; k > 0; --k) std::swap(perm[k], perm[rng() % (k + 1)]);
      }
      perm_epoch = epoch;
    }
    const int64_t index = perm[item % n];
    const int64_t T = data_.frames_of(index);
    int64_t start = 0;
    if (options_.random_start && T > F)
      start = mix_seeds(options_.seed ^ 0xC11F, static_cast<uint64_t>(item)) % (T - F + 1);
    const int64_t length = std::min(F, T - start);  // as MotionDataset::clip
    global_frames += length;
    const int64_t s = i - first;
    if (s < 0 || s >= local) continue;
    const bool origin_from_x1 =
        options_.origin_either && (mix_seeds(options_.seed ^ 0x0419, static_cast<uint64_t>(item)) & 1);
    auto c = data_.clip(index, start, F, options_.swap_roles, origin_from_x1);
    x0[s] = c.x_0;
    x1[s] = c.x_1;
    frames[s] = c.frame;
    labels[s] = data_.label(index);
    lengths[s] = c.length;
    seeds[s] = static_cast<int64_t>(mix_seeds(options_.seed ^ 0x5EED, static_cast<uint64_t>(item)));
    mask[s].narrow(0, 0, c.length).fill_(true);
    local_frames += c.length;
  }
  Batch batch{torch::stack(x0), torch::stack(x1), labels, lengths, mask, torch::stack(frames), seeds};
  batch.sample_share = double(local) / double(B);
  batch.frame_share = double(local_frames) / double(std::max<int64_t>(global_frames, 1));
  return batch;
}

void BatchLoader::produce() {
  int64_t b = next_batch_;
  while (!stop_) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || static_cast<int>(ready_.size()) < options_.prefetch; });
      if (stop_) return;
    }
    try {
      Batch batch = make(b);
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.emplace_back(b, std::move(batch));
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      cv_.notify_all();
      return;
    }
    ++b;
    cv_.notify_all();
  }
}

Batch BatchLoader::next() {
  if (options_.prefetch <= 0) return make(next_batch_++);
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return !ready_.empty() || error_; });
  if (ready_.empty() && error_) std::rethrow_exception(error_);
  Batch batch = std::move(ready_.front().second);
  ready_.pop_front();
  ++next_batch_;
  cv_.notify_all();
  return batch;
}

}  // namespace arflow
