#pragma once
// Small helpers shared by the test programs.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "arflow/rotation.h"

namespace arflow::testing {

// The message of the UserError that f throws; a test failure if it throws none.
inline std::string expect_user_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UserError";
  return "";
}

inline double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a.to(torch::kFloat64) - b.to(torch::kFloat64)).abs().max().item<double>();
}

// How far apart two motions [T,56,3] are: the largest difference of a rotation-matrix entry or of
// a translation coordinate (m). Axis-angle itself is compared only through this: near an angle of
// pi its float32 conversion amplifies a 1e-7 difference of the rotation ~1000x.
inline double motion_diff(const torch::Tensor& a, const torch::Tensor& b) {
  auto rot = [](const torch::Tensor& m) {
    return axis_angle_to_matrix(m.narrow(-2, 0, kNumRows - 1).to(torch::kFloat64));
  };
  return std::max(max_abs_diff(rot(a), rot(b)), max_abs_diff(a.select(-2, kNumRows - 1), b.select(-2, kNumRows - 1)));
}

// The same scene turned by `angle` about the vertical through the world origin and shifted by
// `shift` [3]: every root rotation R -> R_y(angle) R, every translation t -> R_y(angle) t + shift.
// On a skeleton whose rest pelvis lies on the y axis (the default adult) this moves every joint
// rigidly, q -> R_y(angle) q + shift. motion: axis-angle [...,T,56,3k] (persons side by side).
inline torch::Tensor turn_scene(const torch::Tensor& motion, double angle, const torch::Tensor& shift) {
  const double c = std::cos(angle), s = std::sin(angle);
  auto turn = torch::tensor({c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c}, torch::kFloat64).reshape({3, 3});
  auto out = motion.to(torch::kFloat64).clone();
  for (int64_t p = 0; p < motion.size(-1); p += 3) {
    auto root = out.select(-2, 0).narrow(-1, p, 3), t = out.select(-2, kNumRows - 1).narrow(-1, p, 3);
    root.copy_(matrix_to_axis_angle(torch::matmul(turn, axis_angle_to_matrix(root.clone()))));
    t.copy_(torch::matmul(t.clone(), turn.t()) + shift.to(torch::kFloat64));
  }
  return out.to(motion.dtype());
}

// A fresh, empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "arflow-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Random rotations as axis-angle [n,3] with angles uniform in [0, max_angle).
inline torch::Tensor random_axis_angle(int64_t n, double max_angle, torch::ScalarType dtype) {
  auto axis = torch::randn({n, 3}, torch::kFloat64);
  axis = axis / axis.norm(2, -1, true);
  auto angle = torch::rand({n, 1}, torch::kFloat64) * max_angle;
  return (axis * angle).to(dtype);
}

// A person [T,56,3] with rotations of every size up to pi and a wandering root.
inline torch::Tensor random_person(int64_t T) {
  auto person = torch::zeros({T, kNumRows, 3});
  person.narrow(1, 0, kNumJoints)
      .copy_(random_axis_angle(T * kNumJoints, M_PI, torch::kFloat32).view({T, kNumJoints, 3}));
  person.select(1, kTranslationRow).copy_(torch::randn({T, 3}) * 0.5);
  return person;
}

// A person moving smoothly: [T,56,3] axis-angle rotations and a walking root.
inline torch::Tensor moving_person(int64_t T, uint64_t seed) {
  torch::manual_seed(seed);
  auto base = random_axis_angle(kNumRows, 0.4, torch::kFloat32).reshape({1, kNumRows, 3});
  auto drift = random_axis_angle(kNumRows, 0.02, torch::kFloat32).reshape({1, kNumRows, 3});
  auto steps = torch::arange(T, torch::kFloat32).reshape({T, 1, 1});
  auto person = base + steps * drift;
  person.select(1, kNumRows - 1)
      .copy_(torch::stack(
          {0.02f * torch::arange(T, torch::kFloat32) + 1.0f, torch::full({T}, 0.9f), torch::full({T}, 2.0f)}, 1));
  return person;
}

struct Result {
  int code;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, stdin from /dev/null; its exit code (-1 if it did not exit) and output.
inline Result run_shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1 < /dev/null").c_str(), "r");
  std::string output;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

#ifdef ARFLOW_BINARY
// Runs the real `arflow` binary with these arguments.
inline Result run(const std::string& args) { return run_shell(std::string(ARFLOW_BINARY) + " " + args); }

// Starts the real binary with these arguments in the background, stdout and stderr to `log`; its
// pid (the binary's own: the shell execs it).
inline pid_t spawn(const std::string& args, const std::string& log) {
  const std::string line = "exec " + std::string(ARFLOW_BINARY) + " " + args + " > " + log + " 2>&1 < /dev/null";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}
#endif

// The exit code of a spawned process within `seconds` (128 + the signal that killed it); -1 when it
// has not ended by then, and then it is killed.
inline int wait_for_exit(pid_t pid, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() >= end) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Whether `path` exists and is not empty within `seconds`.
inline bool wait_for_file(const std::string& path, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// How often `what` occurs in `text`.
inline int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace arflow::testing
