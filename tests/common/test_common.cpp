// src/common: errors that name their field or file, and files written atomically.
#include <dlfcn.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "arflow/errors.h"
#include "arflow/guidance.h"
#include "arflow/npy.h"
#include "allocator.h"
#include "files.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::TempDir;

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

// A folder where a file belongs is a clear error: HDF5 opened one and threw an exception that is no
// std::exception, which ended `arflow data --data DIR` in std::terminate.
TEST(Files, RequireReadableRefusesAFolderAndAMissingFile) {
  TempDir dir;
  try {
    require_readable(dir.path());
    FAIL() << "a folder passed";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, not a file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(require_readable(dir / "missing.h5"), UserError);
  std::ofstream(dir / "file.h5") << "x";
  EXPECT_NO_THROW(require_readable(dir / "file.h5"));
}

// --threads reaches OpenBLAS's own pool too, where LibTorch runs on OpenBLAS (Debian's).
TEST(ComputeThreads, SetLibTorchAndOpenBlas) {
  const int before = torch::get_num_threads();
  set_compute_threads(1);
  EXPECT_EQ(torch::get_num_threads(), 1);
  using GetThreads = int (*)();
  if (auto blas_threads = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads")))
    EXPECT_EQ(blas_threads(), 1);
  set_compute_threads(before);
}

// The library names the option an error is about as a field, not as a flag (the command line maps
// fields to flags: tools/arflow/flags.h, and Cli.TrainResumeSampleEndToEnd sees --beta-correlation).
TEST(Errors, AnOptionsErrorCarriesItsFieldAndAFilesErrorNone) {
  GuidanceOptions o;
  o.beta_correlation = 1.5;
  try {
    check_guidance(o);
    FAIL() << "beta_correlation 1.5 was accepted";
  } catch (const UserError& e) {
    EXPECT_EQ(e.field(), "beta_correlation");
    EXPECT_EQ(std::string(e.what()), "beta_correlation: " + e.detail());
    EXPECT_NE(e.detail().find("must be in [0, 1]"), std::string::npos) << e.detail();
  }
  try {
    fail("a.npy", "truncated");
  } catch (const UserError& e) {
    EXPECT_EQ(e.field(), "");
    EXPECT_EQ(std::string(e.what()), "a.npy: truncated");
  }
}

// A SIGTERM caught by the first install is still seen after a second one (arflow serve holds its
// stop signals by installing again what main installed: the flag must survive, or a SIGTERM sent
// between the two is lost and the server serves on).
TEST(Interrupts, ASignalCaughtBeforeASecondInstallIsStillSeen) {
  install_interrupt_handler();
  std::raise(SIGTERM);
  install_interrupt_handler();
  EXPECT_TRUE(interrupted());
  { InterruptScope clears; }  // the flag back to 0 for the tests after this one
  EXPECT_FALSE(interrupted());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
