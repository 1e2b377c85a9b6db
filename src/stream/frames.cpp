// The frame formats of `arflow stream` (stream.h): JSON lines and raw float32.
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "arflow/stream.h"

namespace arflow {

namespace {
constexpr int kFrameValues = kNumRows * 3;  // 168

// The message alone: the caller says which frame.
[[noreturn]] void bad(const std::string& what) { throw UserError(what); }

// A JSON number -> float, or UserError for anything else (strings, null, NaN cannot be JSON).
float number(const nlohmann::json& v) {
  if (!v.is_number()) bad("expected a number, got " + std::string(v.type_name()));
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::fabs(d) > 3.4e38) bad("a value is not a finite float32");
  return float(d);
}
}  // namespace

torch::Tensor parse_json_frame(const std::string& line) {
  nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded()) bad("not JSON");
  if (!j.is_array()) bad("expected an array of 56x3 numbers, got " + std::string(j.type_name()));
  std::vector<float> values;
  values.reserve(kFrameValues);
  if (j.size() == size_t(kFrameValues)) {
    for (const auto& v : j) values.push_back(number(v));
  } else if (j.size() == size_t(kNumRows)) {
    for (const auto& row : j) {
      if (!row.is_array() || row.size() != 3) bad("a nested frame is 56 rows of 3 numbers");
      for (const auto& v : row) values.push_back(number(v));
    }
  } else {
    bad("expected 56 rows of 3 or 168 numbers, got an array of " + std::to_string(j.size()));
  }
  return torch::tensor(values).reshape({kNumRows, 3});
}

std::string json_frame(const torch::Tensor& frame) {
  auto f = frame.to(torch::kCPU, torch::kFloat32).contiguous();
  const float* p = f.data_ptr<float>();
  std::string out = "[";
  char buf[64];
  for (int r = 0; r < kNumRows; ++r) {
    std::snprintf(buf, sizeof buf, "%s[%.9g,%.9g,%.9g]", r ? "," : "", p[3 * r], p[3 * r + 1], p[3 * r + 2]);
    out += buf;
  }
  return out + "]";
}

torch::Tensor f32_frame(const float* values) {
  for (int i = 0; i < kFrameValues; ++i)
    if (!std::isfinite(values[i])) bad("value " + std::to_string(i) + " is not finite");
  return torch::from_blob(const_cast<float*>(values), {kNumRows, 3}, torch::kFloat32).clone();
}

}  // namespace arflow
