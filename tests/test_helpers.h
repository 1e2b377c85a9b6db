#pragma once
// Small helpers shared by the test programs.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace arflow::testing {

inline double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a.to(torch::kFloat64) - b.to(torch::kFloat64)).abs().max().item<double>();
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

}  // namespace arflow::testing
