#include "arflow/metrics.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "arflow/rotation.h"

namespace arflow {

torch::Tensor canonical_joints(const Skeleton& skeleton, const torch::Tensor& pairs_in) {
  auto pairs = pairs_in.to(torch::kFloat64);
  if (pairs.dim() != 4 || pairs.size(2) != kNumRows || pairs.size(3) != 6)
    fail("canonical_joints", "pairs must be [N,T,56,6], got " + c10::str(pairs.sizes()));
  auto joints = pair_joints(skeleton, pairs).transpose(1, 2);           // [N,2,T,55,3]
  auto undo = yaw_rotation(-clip_frame_of(pairs).select(-1, 3));        // [N,3,3] R_y(-yaw)
  auto origin = joints.select(1, 0).select(1, 0).select(1, 0).clone();  // actor pelvis, frame 0
  origin.select(-1, 1).zero_();
  auto centred = joints - origin.reshape({-1, 1, 1, 1, 3});
  return torch::matmul(centred, undo.transpose(-1, -2).reshape({-1, 1, 1, 3, 3}));
}

torch::Tensor hand_contact(const torch::Tensor& joints, double reach) {
  if (joints.dim() != 5 || joints.size(1) != 2 || joints.size(3) != kNumJoints || joints.size(4) != 3)
    fail("hand_contact", "joints must be [N,2,T,55,3], got " + c10::str(joints.sizes()));
  std::vector<int64_t> hand = {20, 21};  // wrists, then every finger joint (25..54)
  for (int64_t j = 25; j < kNumJoints; ++j) hand.push_back(j);
  const auto hands = torch::tensor(hand, torch::kLong);
  auto near = [&](const torch::Tensor& mine, const torch::Tensor& theirs) {  // [n,T,55,3] each -> [n]
    auto d = torch::cdist(mine.index_select(2, hands).to(torch::kFloat64), theirs.to(torch::kFloat64));  // [n,T,32,55]
    return d.amin({1, 2, 3}) < reach;
  };
  std::vector<torch::Tensor> out;
  for (int64_t first = 0; first < joints.size(0); first += 32) {  // 32 pairs at a time bound the memory
    auto j = joints.narrow(0, first, std::min<int64_t>(32, joints.size(0) - first));
    out.push_back(near(j.select(1, 0), j.select(1, 1)) | near(j.select(1, 1), j.select(1, 0)));
  }
  return out.empty() ? torch::zeros({0}, torch::kBool) : torch::cat(out);
}

std::vector<bool> contact_classes(const std::vector<std::string>& classes) {
  static const std::vector<std::string> touching = {"push", "handshake", "hug", "high_five", "hand_over"};
  std::vector<bool> out;
  for (const auto& c : classes) out.push_back(std::find(touching.begin(), touching.end(), c) != touching.end());
  return out;
}

double mean_joint_error(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).norm(2, -1).mean().item<double>();
}

double reactor_mpjpe(const torch::Tensor& a, const torch::Tensor& b) {
  return mean_joint_error(a.select(1, 1), b.select(1, 1));
}

torch::Tensor reactor_errors(const torch::Tensor& a, const torch::Tensor& b) {
  return (a.select(1, 1) - b.select(1, 1)).norm(2, -1).flatten(1).mean(1).to(torch::kFloat64);  // [N]
}

torch::Tensor reaction_descriptor(const torch::Tensor& joints) {
  const int64_t T = joints.size(2);
  auto frames = torch::linspace(0, T - 1, 8).round().to(torch::kLong);
  auto body = torch::tensor({0, 4, 5, 7, 8, 9, 15, 16, 17, 18, 20, 21}, torch::kLong);
  return joints.select(1, 1).index_select(1, frames).index_select(2, body).reshape({joints.size(0), -1});
}

namespace {
// `count` row indices in [0, n), drawn with replacement from `generator`.
torch::Tensor draw_rows(int64_t n, int64_t count, at::Generator& generator) {
  return torch::randint(n, {count}, generator, torch::TensorOptions().dtype(torch::kLong));
}
}  // namespace

double diversity(const torch::Tensor& features, int64_t times, uint64_t seed) {
  const int64_t n = features.size(0);
  if (n < 2) fail("diversity", "needs at least 2 rows");
  auto f = features.to(torch::kFloat64);
  auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  auto first = draw_rows(n, times, generator), second = draw_rows(n, times, generator);
  return (f.index_select(0, first) - f.index_select(0, second)).norm(2, -1).mean().item<double>();
}

double per_actor_diversity(const torch::Tensor& features) {
  if (features.dim() != 3 || features.size(0) < 1 || features.size(1) < 2)
    fail("per-actor diversity", "needs features [N,K,F] with K >= 2 reactions per known person");
  auto f = features.to(torch::kFloat64);
  const int64_t K = f.size(1);
  auto distances = torch::cdist(f, f);  // [N,K,K], zero on the diagonal
  return (distances.sum({1, 2}) / double(K * (K - 1))).mean().item<double>();
}

double multimodality(const torch::Tensor& features, const torch::Tensor& labels_in, int64_t num_classes, int64_t times,
                     uint64_t seed) {
  if (features.size(0) != labels_in.size(0) || num_classes < 1)
    fail("multimodality", "needs one label per row and at least one class");
  auto f = features.to(torch::kFloat64);
  auto labels = labels_in.to(torch::kLong).contiguous();
  auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  double total = 0;
  for (int64_t c = 0; c < num_classes; ++c) {
    auto rows = (labels == c).nonzero().flatten();
    if (rows.numel() == 0) continue;  // counted in the divisor all the same
    auto pick = [&] { return rows.index_select(0, draw_rows(rows.numel(), times, generator)); };
    auto a = pick(), b = pick();
    total += (f.index_select(0, a) - f.index_select(0, b)).norm(2, -1).sum().item<double>();
  }
  return total / double(times * num_classes);
}

double recognition_accuracy(const torch::Tensor& logits, const torch::Tensor& labels) {
  if (logits.size(0) != labels.size(0) || logits.size(0) == 0) fail("accuracy", "needs one label per row");
  return (logits.argmax(1) == labels.to(torch::kLong)).to(torch::kFloat64).mean().item<double>();
}

Interval interval_of(const std::vector<double>& values) {
  Interval r;
  const double n = values.size();
  if (values.empty()) return r;
  for (double v : values) r.mean += v / n;
  double squares = 0;
  for (double v : values) squares += (v - r.mean) * (v - r.mean);
  r.regennet_pm = 1.96 * squares / n;
  r.ci95 = n > 1 ? 1.96 * std::sqrt(squares / (n - 1)) / std::sqrt(n) : 0;
  return r;
}

namespace {
torch::Tensor symmetric_sqrt(const torch::Tensor& m) {
  auto eig = torch::linalg::eigh(m, "L");
  auto values = std::get<0>(eig).clamp_min(0).sqrt(), vectors = std::get<1>(eig);
  return torch::matmul(vectors * values.unsqueeze(0), vectors.t());
}
}  // namespace

double frechet_distance(const torch::Tensor& a_in, const torch::Tensor& b_in) {
  auto a = a_in.to(torch::kFloat64), b = b_in.to(torch::kFloat64);
  if (a.size(0) < 2 || b.size(0) < 2) fail("frechet_distance", "needs at least two samples per set");
  auto mu_a = a.mean(0), mu_b = b.mean(0);
  auto cov = [](const torch::Tensor& x, const torch::Tensor& mu) {
    auto d = x - mu;
    return torch::matmul(d.t(), d) / (x.size(0) - 1);
  };
  auto S_a = cov(a, mu_a), S_b = cov(b, mu_b);
  auto root_a = symmetric_sqrt(S_a);
  auto cross = symmetric_sqrt(torch::matmul(root_a, torch::matmul(S_b, root_a)));
  return ((mu_a - mu_b).pow(2).sum() + torch::trace(S_a + S_b - 2 * cross)).item<double>();
}

torch::Tensor half_of_persons(const torch::Tensor& person_of_row, int64_t persons, at::Generator& g) {
  if (persons < 2) fail("half_of_persons", "needs at least two persons");
  auto chosen = torch::zeros({persons}, torch::kBool);  // [persons]
  chosen.index_fill_(0, torch::randperm(persons, g, torch::kLong).narrow(0, 0, persons / 2), true);
  return chosen.index_select(0, person_of_row).nonzero().squeeze(1);  // [M]
}

void percentile_bounds(std::vector<double> statistics, double estimate, Interval& interval) {
  interval.halves = statistics;
  statistics.erase(std::remove_if(statistics.begin(), statistics.end(), [](double v) { return std::isnan(v); }),
                   statistics.end());
  if (statistics.empty()) return;
  std::sort(statistics.begin(), statistics.end());
  double mean = 0;
  for (double v : statistics) mean += v / double(statistics.size());
  const double bias = std::isnan(estimate) ? 0 : mean - estimate;
  auto at = [&](double q) {  // numpy.percentile's "linear": position q (n - 1)
    const double position = q * double(statistics.size() - 1);
    const size_t below = size_t(std::floor(position)), above = std::min(below + 1, statistics.size() - 1);
    return statistics[below] + (position - double(below)) * (statistics[above] - statistics[below]);
  };
  interval.lo = std::max(0.0, at(0.025) - bias);  // every metric of the tables is >= 0
  interval.hi = at(0.975) - bias;
}

}  // namespace arflow
