// src/data: .npy and .npz files, against fixtures written by numpy (tests/fixtures/make_fixtures.py).
#include <filesystem>
#include <fstream>

#include "arflow/errors.h"
#include "arflow/npy.h"
#include "arflow/npz.h"
#include "arflow/rotation.h"
#include "files.h"
#include "hdf5_probe.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::expect_user_error;
using arflow::testing::max_abs_diff;
using arflow::testing::TempDir;
using arflow::testing::turn_scene;

namespace {

std::string fixture(const std::string& name) { return std::string(ARFLOW_FIXTURES) + "/" + name; }

// The arrays make_fixtures.py wrote, rebuilt here from the same closed forms.
struct Expected {
  const char* file;
  torch::Tensor value;
};
std::vector<Expected> byte_exact_fixtures() {
  return {
      {"f32_2x3.npy", torch::arange(6, torch::kFloat32).reshape({2, 3}) / 4},
      {"f64_5.npy", torch::arange(5, torch::kFloat64) - 2.5},
      {"i64_scalar.npy", torch::tensor(42, torch::kInt64)},
      {"u8_3x1x2.npy", torch::arange(6, torch::kUInt8).reshape({3, 1, 2})},
      {"bool_4.npy", torch::tensor({true, false, false, true})},
      {"pair_2x56x6.npy", torch::arange(2 * 56 * 6, torch::kFloat32).reshape({2, 56, 6}) / 1000},
  };
}

bool have_numpy() { return std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") == 0; }

}  // namespace

TEST(Npy, ReadsNumpyFilesAndWritesTheSameBytes) {
  for (const auto& e : byte_exact_fixtures()) {
    auto read = read_npy(fixture(e.file));
    EXPECT_EQ(read.scalar_type(), e.value.scalar_type()) << e.file;
    EXPECT_EQ(read.sizes(), e.value.sizes()) << e.file;
    EXPECT_TRUE(torch::equal(read, e.value)) << e.file;
    EXPECT_EQ(serialize_npy(e.value), read_file_bytes(fixture(e.file))) << e.file << ": bytes differ from numpy's";
  }
}

TEST(Npy, ReadsFortranOrderAndBigEndian) {
  auto expected = torch::arange(12, torch::kFloat32).reshape({3, 4});
  EXPECT_TRUE(torch::equal(read_npy(fixture("f32_fortran_3x4.npy")), expected));
  auto big = read_npy(fixture("f64_bigendian_3x4.npy"));
  EXPECT_EQ(big.scalar_type(), torch::kFloat64);
  EXPECT_TRUE(torch::equal(big, expected.to(torch::kFloat64)));
}

TEST(Npy, WritesNonContiguousTensorsInCOrder) {
  auto t = torch::arange(12, torch::kFloat32).reshape({3, 4}).t();  // [4,3] view
  auto back = parse_npy(serialize_npy(t), "mem");
  EXPECT_TRUE(torch::equal(back, t.contiguous()));
}

TEST(Npy, NumpyLoadsWhatWeWrite) {
  if (!have_numpy()) GTEST_SKIP() << "python3-numpy is not installed (scripts/setup-deps.sh installs it)";
  TempDir dir;
  auto t = torch::arange(2 * 56 * 6, torch::kFloat32).reshape({2, 56, 6}) / 7;
  write_npy(dir / "ours.npy", t);
  std::string cmd = "/usr/bin/python3 -c \"import numpy as np; a = np.load('" + (dir / "ours.npy") +
                    "'); assert a.dtype == np.float32 and a.shape == (2, 56, 6) and a.flags.c_contiguous; "
                    "assert np.array_equal(a, (np.arange(672, dtype=np.float32).reshape(2, 56, 6) / np.float32(7)))\"";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(Npy, BadFilesGiveUserErrorsNamingTheFile) {
  TempDir dir;
  auto good = read_file_bytes(fixture("pair_2x56x6.npy"));
  write_file_atomic(dir / "text.npy", "hello, this is not numpy");
  write_file_atomic(dir / "truncated.npy", good.substr(0, good.size() - 100));
  write_file_atomic(dir / "header_cut.npy", good.substr(0, 40));
  std::string object = serialize_npy(torch::zeros({2}));
  object.replace(object.find("<f4"), 3, "|O8");
  write_file_atomic(dir / "object.npy", object);
  std::string complex = serialize_npy(torch::zeros({2}));
  complex.replace(complex.find("<f4"), 3, "<c8");
  write_file_atomic(dir / "complex.npy", complex);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "missing.npy"); }).find("missing.npy: cannot open"),
            std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "text.npy"); }).find("not a .npy file"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "truncated.npy"); }).find("truncated"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "header_cut.npy"); }).find("truncated"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "object.npy"); }).find("pickled"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "complex.npy"); }).find("unsupported dtype '<c8'"),
            std::string::npos);
  // The shape tuple: a dimension past int64 (found by fuzz_npy: std::stoll threw out_of_range), and
  // text in the tuple, are refused; Python 2 numpy's "2L" is read.
  auto with_shape = [](const std::string& shape) {  // the header keeps its length: padding absorbs the change
    std::string bytes = serialize_npy(torch::zeros({2}));
    const size_t at = bytes.find("(2,)"), newline = bytes.find('\n', at);
    bytes.erase(newline - (shape.size() - 4), shape.size() - 4);  // shapes here are longer than "(2,)"
    bytes.replace(at, 4, shape);
    return bytes;
  };
  EXPECT_NE(
      expect_user_error([&] { parse_npy(with_shape("(99999999999999999999999,)"), "big.npy"); }).find("too large"),
      std::string::npos);
  EXPECT_NE(
      expect_user_error([&] { parse_npy(with_shape("(2,'x')"), "text.npy"); }).find("not a tuple of whole numbers"),
      std::string::npos);
  EXPECT_EQ(parse_npy(with_shape("(2L, )"), "py2.npy").sizes(), (std::vector<int64_t>{2}));
  // A 0 makes the count 0, but the other dimensions still make the strides (fuzz_npy: a c10::Error).
  EXPECT_NE(expect_user_error([&] {
              parse_npy(with_shape("(68, 0, 8100000000800, 56, 6, 56, 6)"), "zero.npy");
            }).find("too large"),
            std::string::npos);
  EXPECT_EQ(parse_npy(with_shape("(0, 56, 6)"), "empty.npy").sizes(), (std::vector<int64_t>{0, 56, 6}));
}

// A version-2 header may be 4 GB. The header was matched with std::regex, which recursed once per
// character: a 200 KB descr or shape overflowed the stack (a SEGV, not an error).
TEST(Npy, HugeHeadersAreScannedWithoutRecursion) {
  auto v2 = [](const std::string& dict) {  // magic, version 2.0, 4-byte length, the dict, 8 bytes of data
    std::string header = dict;
    header.append(63 - (12 + header.size()) % 64, ' ');
    header += '\n';
    std::string bytes = std::string("\x93NUMPY\x02\x00", 8);
    for (int i = 0; i < 4; ++i) bytes += char((header.size() >> (8 * i)) & 0xff);
    return bytes + header + std::string(8, '\0');
  };
  const std::string long_descr =
      "{'descr': '<f4" + std::string(200000, 'x') + "', 'fortran_order': False, 'shape': (2,), }";
  EXPECT_NE(expect_user_error([&] { parse_npy(v2(long_descr), "descr.npy"); }).find("unsupported dtype"),
            std::string::npos);
  std::string ones;
  for (int i = 0; i < 100000; ++i) ones += "1, ";
  const std::string long_shape = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + ones + "), }";
  EXPECT_NE(expect_user_error([&] { parse_npy(v2(long_shape), "shape.npy"); }).find("dimensions"), std::string::npos);
  const std::string spaces =
      "{'descr': '<f4', 'fortran_order': False, 'shape': (2," + std::string(200000, ' ') + "), }";
  EXPECT_EQ(parse_npy(v2(spaces), "spaces.npy").sizes(), (std::vector<int64_t>{2}));
}

TEST(Npz, ReadsNumpySavezStoredAndCompressed) {
  for (const char* name : {"arrays.npz", "arrays_compressed.npz"}) {
    NpzReader npz(fixture(name));
    auto names = npz.names();
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"a", "b"})) << name;
    EXPECT_TRUE(torch::equal(npz.read("a"), torch::arange(6, torch::kFloat32).reshape({2, 3}))) << name;
    EXPECT_TRUE(torch::equal(npz.read("b"), torch::arange(4, torch::kInt32))) << name;
    EXPECT_FALSE(npz.contains("c"));
    EXPECT_NE(expect_user_error([&] { npz.read("c"); }).find(std::string(name) + "[c]: no such array"),
              std::string::npos);
  }
}

TEST(Npz, RoundTripsAndNumpyLoadsIt) {
  TempDir dir;
  auto a = torch::randn({3, 63});
  auto b = torch::arange(10, torch::kInt64);
  for (bool compress : {false, true}) {
    const std::string path = dir / (compress ? "c.npz" : "s.npz");
    write_npz(path, {{"body_pose", a}, {"index", b}}, compress);
    NpzReader npz(path);
    EXPECT_TRUE(torch::equal(npz.read("body_pose"), a));
    EXPECT_TRUE(torch::equal(npz.read("index"), b));
    if (have_numpy()) {
      std::string cmd = "/usr/bin/python3 -c \"import numpy as np; z = np.load('" + path +
                        "'); assert sorted(z.files) == ['body_pose', 'index'] and z['body_pose'].shape == (3, 63) "
                        "and (z['index'] == np.arange(10)).all()\"";
      EXPECT_EQ(std::system(cmd.c_str()), 0) << path;
    }
  }
}

TEST(Npz, NotAZipIsAUserError) {
  TempDir dir;
  write_file_atomic(dir / "fake.npz", "PK? no, just text");
  EXPECT_NE(expect_user_error([&] { NpzReader r(dir / "fake.npz"); }).find("fake.npz: not an .npz file"),
            std::string::npos);
  EXPECT_NE(expect_user_error([&] { NpzReader r(dir / "none.npz"); }).find("none.npz: cannot open"), std::string::npos);
}

// ---------------------------------------------------------------- HDF5 datasets and the loader

#include <H5Cpp.h>

#include "arflow/dataset.h"
#include "arflow/loader.h"
#include "synth.h"

namespace {

torch::Tensor small_motion(int64_t T, double value = 0.1) {
  auto m = torch::full({T, 56, 6}, value);
  m.select(1, 55).narrow(1, 0, 3).copy_(torch::tensor({1.0f, 0.0f, 2.0f}));  // actor translation
  m.select(1, 55).narrow(1, 3, 3).copy_(torch::tensor({1.5f, 0.0f, 3.0f}));  // reactor translation
  return m;
}

// Writes datasets with raw HDF5 (any dtype/shape), as a foreign tool would.
void write_raw_h5(const std::string& path, const std::vector<std::pair<std::string, torch::Tensor>>& sets) {
  H5::H5File file(path, H5F_ACC_TRUNC);
  for (const auto& [key, t] : sets) {
    std::vector<hsize_t> dims(t.sizes().begin(), t.sizes().end());
    auto c = t.contiguous();
    if (c.scalar_type() == torch::kInt32) {
      auto ds = file.createDataSet(key, H5::PredType::NATIVE_INT32, H5::DataSpace(int(dims.size()), dims.data()));
      ds.write(c.data_ptr<int>(), H5::PredType::NATIVE_INT32);
    } else {
      auto f = c.to(torch::kFloat32);
      auto ds = file.createDataSet(key, H5::PredType::NATIVE_FLOAT, H5::DataSpace(int(dims.size()), dims.data()));
      ds.write(f.data_ptr<float>(), H5::PredType::NATIVE_FLOAT);
    }
  }
}

}  // namespace

TEST(Dataset, KeyParsersReadReGenNetsKeys) {
  // ReGenNet's feeder: NTU label = int(key[i+1:i+4]) - 1 with i = key.rfind('A'), keys A001..A026;
  // Chi3D label = int(key.split('_')[-1]), 0..7.
  EXPECT_EQ(label_from_key("S001C001P001R001A001", Flavour::Ntu, {}, "f"), 0);
  EXPECT_EQ(label_from_key("S001C001P001R001A011", Flavour::Ntu, {}, "f"), 10);
  EXPECT_EQ(label_from_key("S018C001P008R001A012", Flavour::Ntu, {}, "f"), 11);
  EXPECT_EQ(label_from_key("S018C001P008R002A026", Flavour::Ntu, {}, "f"), 25);
  EXPECT_EQ(label_from_key("A007_S001A003", Flavour::Ntu, {}, "f"), 2);  // the last 'A' counts
  EXPECT_NE(expect_user_error([] {
              label_from_key("S001C001P001R001A027", Flavour::Ntu, {}, "x.h5");
            }).find("x.h5[S001C001P001R001A027]: NTU action A027 is not a two-person class"),
            std::string::npos);
  EXPECT_THROW(label_from_key("S001C001P001R001A0", Flavour::Ntu, {}, "f"), UserError);
  EXPECT_EQ(label_from_key("s02_Grab_0", Flavour::Chi3d, {}, "f"), 0);
  EXPECT_EQ(label_from_key("s03_Hug 2_4", Flavour::Chi3d, {}, "f"), 4);
  EXPECT_EQ(label_from_key("s04_7", Flavour::Chi3d, {}, "f"), 7);
  EXPECT_THROW(label_from_key("s04_Push_8", Flavour::Chi3d, {}, "f"), UserError);
  EXPECT_THROW(label_from_key("s04_Push_123", Flavour::Chi3d, {}, "f"), UserError);
}

TEST(Dataset, KeyParsersAlsoReadNtuNumbersAndChi3dNames) {
  EXPECT_EQ(label_from_key("S001C001P001R001A050", Flavour::Ntu, {}, "f"), 0);
  EXPECT_EQ(label_from_key("S001C001P001R001A060", Flavour::Ntu, {}, "f"), 10);
  EXPECT_EQ(label_from_key("S018C001P008R001A106", Flavour::Ntu, {}, "f"), 11);
  EXPECT_EQ(label_from_key("S018C001P008R002A120", Flavour::Ntu, {}, "f"), 25);
  EXPECT_EQ(ntu_class_names().size(), 26u);
  EXPECT_NE(expect_user_error([] {
              label_from_key("S001C001P001R001A061", Flavour::Ntu, {}, "x.h5");
            }).find("x.h5[S001C001P001R001A061]: NTU action A061 is not a two-person class"),
            std::string::npos);
  EXPECT_THROW(label_from_key("no_label_here", Flavour::Ntu, {}, "f"), UserError);
  EXPECT_EQ(label_from_key("s02_Grab", Flavour::Chi3d, {}, "f"), 0);
  EXPECT_EQ(label_from_key("s03_HoldingHands", Flavour::Chi3d, {}, "f"), 3);
  EXPECT_EQ(label_from_key("s04_Push 2", Flavour::Chi3d, {}, "f"), 7);
  EXPECT_EQ(label_from_key("s04_Hug", Flavour::Chi3d, {}, "f"), 4);
  EXPECT_THROW(label_from_key("s04_Dance", Flavour::Chi3d, {}, "f"), UserError);
  EXPECT_EQ(label_from_key("N000012A003", Flavour::Synth, {"a", "b", "c"}, "f"), 2);
  EXPECT_THROW(label_from_key("N000012A004", Flavour::Synth, {"a", "b", "c"}, "f"), UserError);
  EXPECT_THROW(label_from_key("X000012A001", Flavour::Synth, {"a"}, "f"), UserError);
}

TEST(Dataset, WriteReadRoundTripAndFlavourDetection) {
  TempDir dir;
  std::vector<RawSequence> seqs = {{"N000000A001", small_motion(5), 0, {{"style", 1}}},
                                   {"N000001A002", small_motion(7, 0.2), 1, {}}};
  write_dataset(dir / "s.h5", {"push", "wave"}, seqs);
  auto back = read_dataset(dir / "s.h5");
  EXPECT_EQ(back.flavour, Flavour::Synth);
  EXPECT_EQ(back.classes, (std::vector<std::string>{"push", "wave"}));
  ASSERT_EQ(back.sequences.size(), 2u);
  EXPECT_TRUE(torch::equal(back.sequences[1].motion, seqs[1].motion));
  EXPECT_EQ(back.sequences[1].label, 1);
  EXPECT_EQ(back.sequences[0].attributes.at("style"), 1.0);
  // The structure alone: the same keys, labels, classes and attributes, no motion read.
  auto structure = read_dataset_structure(dir / "s.h5");
  EXPECT_EQ(structure.flavour, Flavour::Synth);
  EXPECT_EQ(structure.classes, back.classes);
  ASSERT_EQ(structure.sequences.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(structure.sequences[i].key, back.sequences[i].key);
    EXPECT_EQ(structure.sequences[i].label, back.sequences[i].label);
    EXPECT_EQ(structure.sequences[i].attributes, back.sequences[i].attributes);
    EXPECT_FALSE(structure.sequences[i].motion.defined());
  }
  // Labels and flavour detected from the keys: NTU's numbers and Chi3D's names, then files with
  // exactly ReGenNet's keys: NTU120-AS (A001..A026) and Chi3D-AS (_<0..7>).
  auto labels_of = [&](const std::string& name, std::vector<std::string> keys, Flavour flavour,
                       std::vector<int> labels) {
    std::vector<std::pair<std::string, torch::Tensor>> content;
    for (const auto& k : keys) content.push_back({k, small_motion(4)});
    write_raw_h5(dir / name, content);
    auto d = read_dataset(dir / name);
    EXPECT_EQ(d.flavour, flavour) << name;
    for (size_t i = 0; i < labels.size(); ++i) EXPECT_EQ(d.sequences[i].label, labels[i]) << name << " " << keys[i];
    return d;
  };
  labels_of("ntu.h5", {"S001C001P001R001A055", "S001C001P001R001A110"}, Flavour::Ntu, {5, 15});
  labels_of("chi3d.h5", {"s02_Grab", "s03_Kick"}, Flavour::Chi3d, {0, 5});
  labels_of("regennet_ntu.h5", {"S001C001P001R001A001", "S017C003P020R002A026"}, Flavour::Ntu, {0, 25});
  auto rc = labels_of("regennet_chi3d.h5", {"s02_Hug 1_4", "s03_Push 2_7"}, Flavour::Chi3d, {4, 7});
  // NTU keys that also end in _<digit>: NTU wins (every key parses as NTU).
  labels_of("ntu_suffix.h5", {"S001C001P001R001A001_0", "S001C001P001R001A005_1"}, Flavour::Ntu, {0, 4});
  EXPECT_EQ(rc.classes[rc.sequences[1].label], "Push");
}

TEST(Dataset, BadFilesNameTheFileAndKey) {
  TempDir dir;
  write_file_atomic(dir / "text.h5", "not hdf5 at all");
  write_raw_h5(dir / "rank.h5", {{"S001A050", torch::zeros({4, 336})}});
  write_raw_h5(dir / "shape.h5", {{"S001A050", torch::zeros({4, 55, 6})}});
  write_raw_h5(dir / "dtype.h5", {{"S001A050", torch::zeros({4, 56, 6}, torch::kInt32)}});
  auto nan = small_motion(4);
  nan[2][3][1] = NAN;
  write_raw_h5(dir / "nan.h5", {{"S001A050", nan}, {"S001A051", small_motion(4)}});
  write_raw_h5(dir / "label.h5", {{"S001A050", small_motion(4)}, {"S001A200", small_motion(4)}});
  { H5::H5File empty(dir / "empty.h5", H5F_ACC_TRUNC); }
  {  // a dataset created and never written: its contiguous storage is not allocated
    H5::H5File unwritten(dir / "unwritten.h5", H5F_ACC_TRUNC);
    const hsize_t dims[3] = {4, kNumRows, 6};
    unwritten.createDataSet("S001A050", H5::PredType::NATIVE_FLOAT, H5::DataSpace(3, dims));
  }
  {  // 'classes' as three variable-length strings: H5Aread would write three pointers into one
    write_raw_h5(dir / "classes_array.h5", {{"N000000A001", small_motion(4)}});
    H5::H5File file(dir / "classes_array.h5", H5F_ACC_RDWR);
    const hsize_t three = 3;
    const char* names[3] = {"[\"a\",", "\"b\",", "\"c\"]"};
    H5::StrType vl(H5::PredType::C_S1, H5T_VARIABLE);
    file.createAttribute("classes", vl, H5::DataSpace(1, &three)).write(vl, names);
  }
  {  // 'classes' as a null variable-length string (HDF5's C++ string read crashed on it)
    write_raw_h5(dir / "classes_null.h5", {{"N000000A001", small_motion(4)}});
    H5::H5File file(dir / "classes_null.h5", H5F_ACC_RDWR);
    const char* null = nullptr;
    H5::StrType vl(H5::PredType::C_S1, H5T_VARIABLE);
    file.createAttribute("classes", vl, H5::DataSpace(H5S_SCALAR)).write(vl, &null);
  }
  {  // 'classes' as a number
    write_raw_h5(dir / "classes_number.h5", {{"N000000A001", small_motion(4)}});
    H5::H5File file(dir / "classes_number.h5", H5F_ACC_RDWR);
    const double one = 1;
    file.createAttribute("classes", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
        .write(H5::PredType::NATIVE_DOUBLE, &one);
  }
  {  // chunked, created and never written: every chunk would read as the fill value (zeros)
    H5::H5File file(dir / "chunked_unwritten.h5", H5F_ACC_TRUNC);
    const hsize_t dims[3] = {4, kNumRows, 6}, chunk[3] = {2, kNumRows, 6};
    H5::DSetCreatPropList chunked;
    chunked.setChunk(3, chunk);
    file.createDataSet("S001A050", H5::PredType::NATIVE_FLOAT, H5::DataSpace(3, dims), chunked);
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"chunked_unwritten.h5", "chunked_unwritten.h5[S001A050]: is chunked and some of its chunks were never written"},
      {"missing.h5", "missing.h5: cannot open"},
      {"text.h5", "text.h5: not an HDF5 file"},
      {"rank.h5", "rank.h5[S001A050]: rank 2, expected [T,56,6]"},
      {"shape.h5", "shape.h5[S001A050]: shape [4,55,6]"},
      {"dtype.h5", "dtype.h5[S001A050]: dtype is not floating point"},
      {"nan.h5", "nan.h5[S001A050]: motion contains NaN or Inf (first at index [2,3,1])"},
      {"label.h5", "label.h5[S001A200]: NTU action A200"},
      {"empty.h5", "empty.h5: holds no sequences"},
      {"unwritten.h5", "unwritten.h5[S001A050]: stores 0 bytes of the 5376 its shape needs"},
      {"classes_array.h5", "classes_array.h5: root attribute 'classes': must be one string, it holds 3 elements"},
      {"classes_null.h5",
       "classes_null.h5: root attribute 'classes': must be one string, it is a null variable-length string"},
      {"classes_number.h5", "classes_number.h5: root attribute 'classes': must be one string, it is not a string"},
  };
  for (const auto& [file, message] : cases) {
    auto what = expect_user_error([&] { read_dataset(dir / file); });
    EXPECT_NE(what.find(message), std::string::npos) << what;
  }
  {  // a variable-length 'classes' string (as h5py writes a Python str) is read like our fixed-length one
    write_raw_h5(dir / "classes_vl.h5", {{"N000000A001", small_motion(4)}});
    H5::H5File file(dir / "classes_vl.h5", H5F_ACC_RDWR);
    const char* names = "[\"wave\"]";
    H5::StrType vl(H5::PredType::C_S1, H5T_VARIABLE);
    file.createAttribute("classes", vl, H5::DataSpace(H5S_SCALAR)).write(vl, &names);
  }
  EXPECT_EQ(read_dataset(dir / "classes_vl.h5").classes, std::vector<std::string>{"wave"});
  // --skip-bad: the corrupt sequence is dropped, the good one kept.
  auto kept = read_dataset(dir / "nan.h5", Flavour::Auto, /*skip_bad=*/true);
  ASSERT_EQ(kept.sequences.size(), 1u);
  EXPECT_EQ(kept.sequences[0].key, "S001A051");
  EXPECT_THROW(read_dataset(dir / "rank.h5", Flavour::Auto, true), UserError);  // nothing left
}

// All sequences together are capped (each is capped alone too), --skip-bad or not, and the structure
// read sees it before any motion is read. The cap is lowered here: the real one is 2M frames.
TEST(Dataset, TheFileAsAWholeIsCapped) {
  TempDir dir;
  write_raw_h5(dir / "three.h5",
               {{"S001A050", small_motion(4)}, {"S001A051", small_motion(4)}, {"S001A052", small_motion(4)}});
  set_hdf5_total_frames_cap(10);
  const auto what = expect_user_error([&] { read_dataset(dir / "three.h5"); });
  const auto skipping = expect_user_error([&] { read_dataset(dir / "three.h5", Flavour::Auto, true); });
  const auto structure = expect_user_error([&] { read_dataset_structure(dir / "three.h5"); });
  set_hdf5_total_frames_cap(12);
  const auto at_the_cap = read_dataset(dir / "three.h5").sequences.size();
  set_hdf5_total_frames_cap(2000000);
  for (const auto& w : {what, skipping, structure})
    EXPECT_NE(w.find("three.h5: holds more than 10 frames in all (3 sequences read so far)"), std::string::npos) << w;
  EXPECT_EQ(at_the_cap, 3u);
}

TEST(Loader, ClipsOffsetByTheActorsFirstFramePadAndMask) {
  RawDataset raw{"mem", Flavour::Synth, {"a"}, {}};
  auto m = small_motion(5);
  m.select(1, 0).zero_();                                       // both face +z: the frame only shifts
  for (int64_t k = 0; k < 5; ++k) m[k][55][2] = 2.0 + 0.1 * k;  // the actor walks along z
  raw.sequences.push_back({"N000000A001", m, 0, {}});
  MotionDataset data(raw);
  auto c = data.clip(0, 1, 8);
  EXPECT_EQ(c.length, 4);
  EXPECT_NEAR(c.frame[2].item<float>(), 2.1, 1e-6);
  EXPECT_EQ(c.frame[3].item<float>(), 0.0f);  // heading of the identity
  auto x0 = c.x_0.reshape({8, 56, 6}), x1 = c.x_1.reshape({8, 56, 6});
  EXPECT_LT(x0[0][55].abs().max().item<float>(), 1e-6);  // the actor starts at the origin
  EXPECT_NEAR(x0[3][55][2].item<float>(), 0.3, 1e-5);
  EXPECT_NEAR(x1[0][55][0].item<float>(), 0.5, 1e-6);  // reactor: 1.5 - 1.0
  EXPECT_NEAR(x1[0][55][2].item<float>(), 3.0 - 2.1, 1e-5);
  EXPECT_TRUE(torch::equal(x0[7], x0[3]));  // padded with the last frame
  auto r = axis_angle_to_rotation_6d(torch::full({3}, 0.1));
  EXPECT_LT(max_abs_diff(x0[2][10], r), 1e-6);  // 6D rotations
  auto swapped = data.clip(0, 0, 5, /*swap_roles=*/true);
  EXPECT_NEAR(swapped.frame[0].item<float>(), 1.5, 1e-6);  // the reactor is now x_0
}

// A sequence turned about the vertical and shifted gives the same training clips (and so the same
// loss): the clip frame turns with the scene, for either person defining it.
TEST(Loader, ATurnedSceneGivesTheSameClips) {
  torch::manual_seed(5);
  auto m = (0.5 * torch::randn({12, 56, 6})).to(torch::kFloat32);
  m.select(1, 55).copy_(torch::randn({12, 6}));
  RawDataset raw{"mem", Flavour::Synth, {"a"}, {}};
  raw.sequences.push_back({"N000000A001", m, 0, {}});
  raw.sequences.push_back({"N000001A001", turn_scene(m, 2.2, torch::tensor({3.0, 0.1, -4.0})), 0, {}});
  MotionDataset data(raw);
  for (bool from_x1 : {false, true})
    for (bool swap : {false, true}) {
      auto a = data.clip(0, 2, 8, swap, from_x1), b = data.clip(1, 2, 8, swap, from_x1);
      EXPECT_LT(max_abs_diff(a.x_0, b.x_0), 2e-5) << from_x1 << swap;
      EXPECT_LT(max_abs_diff(a.x_1, b.x_1), 2e-5) << from_x1 << swap;
      EXPECT_GT(std::abs(b.frame[3].item<float>() - a.frame[3].item<float>()), 0.1);
    }
}

TEST(Loader, BatchesAreDeterministicResumableAndPrefetchDoesNotChangeThem) {
  TempDir dir;
  write_synth_dataset(dir.path().string(), 23, 3, SynthOptions{});
  MotionDataset data(read_dataset(dir / "synth_train.h5"));
  ASSERT_EQ(data.size(), 23);
  LoaderOptions o;
  o.batch_size = 5;
  o.clip_frames = 40;
  o.seed = 3;
  BatchLoader straight(data, o);
  std::vector<Batch> first;
  for (int i = 0; i < 7; ++i) first.push_back(straight.next());  // crosses an epoch boundary
  EXPECT_EQ(first[0].x_0.sizes(), (std::vector<int64_t>{5, 40, 336}));
  EXPECT_EQ(first[0].mask.sum().item<int64_t>(), 5 * 40);
  BatchLoader resumed(data, o, 4);
  EXPECT_TRUE(torch::equal(resumed.next().x_1, first[4].x_1));
  EXPECT_EQ(resumed.position(), 5);
  o.prefetch = 0;
  BatchLoader plain(data, o);
  for (int i = 0; i < 7; ++i) {
    auto b = plain.next();
    EXPECT_TRUE(torch::equal(b.x_0, first[i].x_0)) << i;
    EXPECT_TRUE(torch::equal(b.labels, first[i].labels)) << i;
  }
  // Each epoch visits every sequence once: each row of a one-epoch batch is the clip of exactly one
  // sequence, and every sequence has exactly one row (clips from frame 0, so they can be matched).
  o.prefetch = 2;
  o.batch_size = 23;
  o.random_start = false;
  BatchLoader epoch(data, o);
  auto batch = epoch.next();
  std::vector<int> rows_of(23, 0);
  for (int64_t row = 0; row < 23; ++row)
    for (int64_t index = 0; index < 23; ++index)
      if (torch::equal(batch.x_1[row], data.clip(index, 0, 40).x_1)) ++rows_of[index];
  EXPECT_EQ(rows_of, std::vector<int>(23, 1));
  EXPECT_EQ(std::get<0>(torch::_unique(batch.labels)).numel(), 10);
  o.random_start = true;
  o.seed = 4;
  BatchLoader other(data, o);
  EXPECT_FALSE(torch::equal(other.next().x_0, BatchLoader(data, LoaderOptions{23, 40, 3}).next().x_0));
}

// origin: either: each clip's frame owner (Batch::owners) names the person who starts at the
// origin, and both owners occur.
TEST(Loader, OriginEitherMarksWhoseFrameEachClipIsIn) {
  TempDir dir;
  write_synth_dataset(dir.path().string(), 16, 3, SynthOptions{});
  MotionDataset data(read_dataset(dir / "synth_train.h5"));
  LoaderOptions o;
  o.batch_size = 16;
  o.clip_frames = 20;
  o.origin_either = true;
  auto b = BatchLoader(data, o).next();
  ASSERT_EQ(b.owners.sizes(), (std::vector<int64_t>{16}));
  const int64_t ones = b.owners.sum().item<int64_t>();
  EXPECT_GT(ones, 0);
  EXPECT_LT(ones, 16);
  auto root_at_start = [](const torch::Tensor& x) {  // [B,T,336] -> [B] |first-frame root translation|
    return x.reshape({x.size(0), x.size(1), 56, 6}).select(1, 0).select(1, 55).narrow(1, 0, 3).abs().amax(1);
  };
  auto at_origin_x1 = root_at_start(b.x_1) < 1e-5, at_origin_x0 = root_at_start(b.x_0) < 1e-5;
  EXPECT_TRUE(torch::equal(at_origin_x1, b.owners == 1));
  EXPECT_TRUE(torch::equal(at_origin_x0, b.owners == 0));
  o.origin_either = false;
  EXPECT_EQ(BatchLoader(data, o).next().owners.sum().item<int64_t>(), 0);
}

TEST(Loader, StatsAreThoseOfTrainingClipsAndConstantFeaturesAreNotScaled) {
  // Two sequences walking along z, 40 frames, clips of 10: the statistics are the real frames' of
  // the clips the loader makes (origin at each clip's start), not of the whole sequences.
  std::vector<RawSequence> seqs;
  for (int i = 0; i < 2; ++i) {
    auto m = torch::zeros({40, kNumRows, 6});
    m.select(1, kTranslationRow).select(1, 2).copy_(torch::arange(40) * 0.1);  // actor walks 0.1 m a frame
    m.select(1, kTranslationRow).select(1, 5).copy_(torch::arange(40) * 0.1 + 1);
    m.select(1, 1).select(1, 0).copy_(torch::linspace(-0.5, 0.5, 40) * (i + 1));  // left hip swings
    seqs.push_back({"N00000" + std::to_string(i) + "A001", m, 0, {}});
  }
  MotionDataset data(RawDataset{"mem", Flavour::Synth, {"walk"}, seqs});
  LoaderOptions o{4, 10, 1};
  auto stats = training_clip_stats(data, o);
  // Recompute by hand over one epoch of the same loader.
  o.prefetch = 0;
  BatchLoader loader(data, o);
  std::vector<torch::Tensor> frames;
  for (int64_t b = 0; b < loader.batches_per_epoch(); ++b) {
    auto batch = loader.next();
    // One epoch exactly: batch 0 holds items 0..3 of 2 sequences; items 2, 3 belong to the next epoch.
    for (int64_t i = 0; i < batch.x_0.size(0) && b * 4 + i < data.size(); ++i) {
      const int64_t n = batch.lengths[i].item<int64_t>();
      frames.push_back(batch.x_0[i].narrow(0, 0, n));
      frames.push_back(batch.x_1[i].narrow(0, 0, n));
    }
  }
  auto all = torch::cat(frames).to(torch::kFloat64);
  const int64_t tz = kTranslationRow * 6 + 2;  // actor/reactor z translation, relative to the clip start
  EXPECT_NEAR(stats.mean[tz].item<double>(), all.select(1, tz).mean().item<double>(), 1e-5);
  EXPECT_NEAR(stats.std[tz].item<double>(), all.select(1, tz).std().item<double>(), 1e-5);
  EXPECT_LT(stats.mean[tz].item<double>(), 1.5);  // whole sequences would give a mean near 2.4
  // The hip's 6D entries vary; the rotation rows that never move are centred and not scaled.
  EXPECT_LT(stats.std[6 + 4].item<double>(), 0.9);
  EXPECT_GT(stats.std[6 + 4].item<double>(), kConstantStd);
  EXPECT_EQ(stats.std[2 * 6].item<float>(), 1.0f);           // joint 2's rotation never changes
  EXPECT_NEAR(stats.mean[2 * 6].item<float>(), 1.0f, 1e-6);  // its first 6D entry is 1 (identity)
}

#include <nlohmann/json.hpp>

#include "arflow/checkpoint.h"
#include "arflow/config.h"
#include "arflow/model.h"

// Every input the fuzz harnesses (fuzz/) found to crash, hang or escape as a non-UserError, kept in
// fuzz/regressions/<harness>/: through the normal build, each is read or refused with a UserError.
TEST(FuzzRegressions, EveryFoundInputIsReadOrRefusedWithAUserError) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(ARFLOW_SOURCE_DIR) / "fuzz" / "regressions";
  auto micro = config_from_json(nlohmann::json::parse(R"({"model": {"layers": 1, "d_model": 8, "heads": 1, "ff": 8,
      "max_frames": 8}, "train": {"ema": 0, "clip_frames": 3, "batch": 2, "steps": 1}})"),
                                "micro");
  ARFlowNet net(micro.model);
  int inputs = 0;
  for (const auto& dir : fs::directory_iterator(root))
    for (const auto& file : fs::directory_iterator(dir.path())) {
      const std::string harness = dir.path().filename().string(), path = file.path().string();
      const std::string bytes = read_file_bytes(path);
      ++inputs;
      try {
        if (harness == "npy") parse_npy(bytes, path);
        if (harness == "npz") {
          NpzReader npz(path);
          for (const auto& name : npz.names()) npz.read(name);
        }
        if (harness == "h5") read_dataset(path, Flavour::Auto, true);
        if (harness == "config") config_from_json(nlohmann::json::parse(bytes), path);
        if (harness == "checkpoint") load_checkpoint(path, micro, {{"model", net.ptr().get()}}, nullptr, false);
      } catch (const UserError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << path << ": not a UserError: " << e.what();
      }
    }
  EXPECT_GE(inputs, 7);
}

// ---------------------------------------------------------------- the role annotation (role_annotation.h)

#include "role_annotation.h"

using arflow::testing::moving_person;

TEST(Roles, AnnotationChangesAtEachSwitchAndIsReadFromTheAttributes) {
  EXPECT_TRUE(torch::equal(acting_person(1, {3, 6}, 8), torch::tensor({1, 1, 1, 0, 0, 0, 1, 1}, torch::kLong)));
  EXPECT_TRUE(torch::equal(acting_person(0, {}, 3), torch::zeros({3}, torch::kLong)));
  RawSequence seq{"N000000A001",
                  torch::zeros({5, kNumRows, 6}),
                  0,
                  {{"first_actor", 0}, {"segments", 3}, {"switch_1", 2}, {"switch_2", 4}}};
  EXPECT_TRUE(torch::equal(acting_person(seq, "s"), torch::tensor({0, 0, 1, 1, 0}, torch::kLong)));
  for (auto [name, bad] : std::vector<std::pair<std::string, double>>{
           {"first_actor", 2}, {"switch_2", 1}, {"switch_1", -1}, {"segments", 0.5}}) {
    auto broken = seq;
    broken.attributes[name] = bad;
    EXPECT_THROW(acting_person(broken, "s"), UserError) << name;
  }
  seq.attributes.erase("first_actor");
  EXPECT_THROW(acting_person(seq, "s"), UserError);
}

TEST(Roles, WindowsAreTheCausalPastOfOnePersonAndLabelledByItsRole) {
  const int64_t T = 7, W = 3;
  auto person = moving_person(T, 9);
  auto windows = person_windows(person, W);  // [T,W,56,6]
  ASSERT_EQ(windows.sizes(), (std::vector<int64_t>{T, W, kNumRows, 6}));
  for (int64_t h = 0; h < T; ++h)
    for (int64_t i = 0; i < W; ++i) {
      const int64_t frame = std::max<int64_t>(0, h - W + 1 + i);  // never a frame after h
      EXPECT_TRUE(torch::equal(windows[h][i].narrow(-1, 0, 3), person[frame])) << h << " " << i;
      EXPECT_TRUE(torch::equal(windows[h][i].narrow(-1, 3, 3), person[frame]));
    }
  RawDataset data{"d.h5", Flavour::Synth, {"x"}, {}};
  data.sequences.push_back({"N000000A001",
                            torch::cat({person, moving_person(T, 10)}, -1),
                            0,
                            {{"first_actor", 1}, {"segments", 2}, {"switch_1", 4}}});
  auto w = role_windows(data, W, 2);  // frames 0, 2, 4, 6 of persons A then B
  ASSERT_EQ(w.size(), 8u);
  const int expected[8] = {1, 1, 0, 0, 0, 0, 1, 1};  // A reacts in frames 0..3, acts in 4..6; B the opposite
  for (size_t k = 0; k < w.size(); ++k) {
    EXPECT_EQ(w[k].label, expected[k]) << k;
    EXPECT_EQ(role_class_names()[w[k].label], expected[k] == 0 ? "acting" : "reacting");
  }
  EXPECT_TRUE(torch::equal(w[5].motion, person_windows(data.sequences[0].motion.narrow(-1, 3, 3), W)[2]));
  // a stride keeps the windows of frames 0, stride, ... only: T = 7, stride 3 -> frames 0, 3, 6
  auto strided = person_windows(person, W, 3);
  ASSERT_EQ(strided.size(0), 3);
  for (int64_t k = 0; k < 3; ++k) EXPECT_TRUE(torch::equal(strided[k], windows[3 * k])) << k;
}
