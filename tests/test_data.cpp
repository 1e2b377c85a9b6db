// src/data: .npy and .npz files, against fixtures written by numpy (tests/fixtures/make_fixtures.py).
#include <filesystem>
#include <fstream>

#include "arflow/errors.h"
#include "arflow/files.h"
#include "arflow/npy.h"
#include "arflow/npz.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;
using arflow::testing::TempDir;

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

std::string expect_user_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UserError";
  return "";
}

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
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "missing.npy"); }).find("missing.npy: cannot open"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "text.npy"); }).find("not a .npy file"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "truncated.npy"); }).find("truncated"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "header_cut.npy"); }).find("truncated"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "object.npy"); }).find("pickled"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { read_npy(dir / "complex.npy"); }).find("unsupported dtype '<c8'"), std::string::npos);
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
    EXPECT_NE(expect_user_error([&] { npz.read("c"); }).find(std::string(name) + "[c]: no such array"), std::string::npos);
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
  EXPECT_NE(expect_user_error([&] { NpzReader r(dir / "fake.npz"); }).find("fake.npz: not an .npz file"), std::string::npos);
  EXPECT_NE(expect_user_error([&] { NpzReader r(dir / "none.npz"); }).find("none.npz: cannot open"), std::string::npos);
}

TEST(AtomicOutput, FailureLeavesNeitherFinalNorTemporaryFile) {
  TempDir dir;
  const std::string path = dir / "out.npy";
  write_npy(path, torch::ones({2}));
  const std::string before = read_file_bytes(path);
  try {
    AtomicOutput out(path);
    std::ofstream(out.temp_path()) << "partial";
    throw std::runtime_error("crash while writing");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_file_bytes(path), before);  // the previous file is intact
  int files = 0;
  for (auto& entry : std::filesystem::directory_iterator(dir.path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);  // and no temporary is left behind
  EXPECT_THROW(write_npy(dir / "no/such/folder/x.npy", torch::ones({2})), UserError);
}
