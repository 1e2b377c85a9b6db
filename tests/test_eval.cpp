// src/eval: the Fréchet distance against Gaussians in closed form.
#include "arflow/errors.h"
#include "arflow/metrics.h"
#include "test_helpers.h"

using namespace arflow;

namespace {
// n points in d dims whose sample mean is exactly 0 and sample covariance exactly I (whitened).
torch::Tensor whitened(int64_t n, int64_t d, uint64_t seed) {
  torch::manual_seed(seed);
  auto z = torch::randn({n, d}, torch::kFloat64);
  z = z - z.mean(0);
  auto cov = torch::matmul(z.t(), z) / (n - 1);
  auto L = torch::linalg::cholesky(cov);
  return torch::matmul(z, torch::inverse(L).t());  // cov = L^-1 C L^-T = I
}
}  // namespace

TEST(Frechet, MatchesTheClosedFormForGaussiansWithCommutingCovariances) {
  const int64_t n = 500, d = 4;
  // A random rotation Q: covariances Q diag(la) Q^T and Q diag(lb) Q^T commute, and then
  // FD = |mu_a - mu_b|^2 + sum_i (sqrt(la_i) - sqrt(lb_i))^2.
  auto Q = std::get<0>(torch::linalg::qr(torch::randn({d, d}, torch::kFloat64)));
  auto la = torch::tensor({4.0, 1.0, 0.25, 2.0}, torch::kFloat64), lb = torch::tensor({1.0, 1.0, 1.0, 0.5}, torch::kFloat64);
  auto mu_a = torch::tensor({1.0, 0.0, -2.0, 0.5}, torch::kFloat64), mu_b = torch::tensor({0.0, 0.5, -1.0, 0.5}, torch::kFloat64);
  auto A = torch::matmul(whitened(n, d, 1) * la.sqrt(), Q.t()) + mu_a;
  auto B = torch::matmul(whitened(n + 77, d, 2) * lb.sqrt(), Q.t()) + mu_b;
  const double closed = ((mu_a - mu_b).pow(2).sum() + (la.sqrt() - lb.sqrt()).pow(2).sum()).item<double>();
  EXPECT_NEAR(frechet_distance(A, B), closed, 1e-9);
  EXPECT_NEAR(frechet_distance(A, A), 0.0, 1e-9);
  // 1-D: (mu_a - mu_b)^2 + (sigma_a - sigma_b)^2.
  auto a1 = whitened(300, 1, 3) * 2.0 + 1.0, b1 = whitened(200, 1, 4) * 0.5 - 1.0;
  EXPECT_NEAR(frechet_distance(a1, b1), 4.0 + 2.25, 1e-9);
  // It depends on the means and on the spreads separately.
  EXPECT_NEAR(frechet_distance(A + torch::tensor({0.5, 0.0, 0.0, 0.0}, torch::kFloat64), A), 0.25, 1e-9);
  EXPECT_THROW(frechet_distance(A.narrow(0, 0, 1), B), UserError);
}

TEST(Diversity, ZeroForIdenticalRowsAndScalesWithTheSpread) {
  auto same = torch::ones({20, 5}, torch::kFloat64);
  EXPECT_EQ(diversity(same), 0.0);
  torch::manual_seed(2);
  auto spread = torch::randn({200, 5}, torch::kFloat64);
  torch::manual_seed(3);
  const double d = diversity(spread);
  EXPECT_GT(d, 1.0);  // E|a - b| for 5-d standard normals is about 3
  torch::manual_seed(3);
  EXPECT_NEAR(diversity(spread * 2), 2 * d, 1e-12);  // same pairs, twice the distances
  EXPECT_THROW(diversity(torch::ones({1, 5})), std::exception);
}
