// The diffusion baseline's DDPM (diffusion.h): cosine schedule, respacing, the forward process and
// ancestral sampling, as ReGenNet's diffusion/gaussian_diffusion.py and respace.py.
#include <cmath>

#include "arflow/errors.h"
#include "diffusion.h"

namespace arflow {

DiffusionSchedule cosine_schedule(int64_t steps) {
  auto alpha_bar = [](double s) { return std::pow(std::cos((s + 0.008) / 1.008 * M_PI / 2), 2); };
  std::vector<double> betas;
  for (int64_t i = 0; i < steps; ++i)
    betas.push_back(std::min(1 - alpha_bar(double(i + 1) / steps) / alpha_bar(double(i) / steps), 0.999));
  DiffusionSchedule s;
  for (int64_t i = 0; i < steps; ++i) s.timesteps.push_back(i);
  s.betas = torch::tensor(betas, torch::kFloat64);
  s.alphas_cumprod = torch::cumprod(1 - s.betas, 0);
  return s;
}

std::vector<int64_t> respaced_timesteps(int64_t steps, int64_t count) {
  for (int64_t stride = 1; stride <= steps; ++stride)
    if ((steps + stride - 1) / stride == count) {
      std::vector<int64_t> use;
      for (int64_t t = 0; t < steps; t += stride) use.push_back(t);
      return use;
    }
  fail_field("steps", "no even respacing of " + std::to_string(steps) + " diffusion steps gives " +
                          std::to_string(count) + " (e.g. 2, 5, 10, 100)");
}

DiffusionSchedule respace(const DiffusionSchedule& full, const std::vector<int64_t>& use) {
  DiffusionSchedule s;
  s.timesteps = use;
  std::vector<double> betas;
  double previous = 1;
  auto ac = full.alphas_cumprod.accessor<double, 1>();
  for (int64_t t : use) {
    betas.push_back(1 - ac[t] / previous);
    previous = ac[t];
  }
  s.betas = torch::tensor(betas, torch::kFloat64);
  s.alphas_cumprod = torch::cumprod(1 - s.betas, 0);
  return s;
}

namespace {
// Per-row coefficients [B] broadcast to x: [B,...].
torch::Tensor rows(const torch::Tensor& values, const torch::Tensor& x) {
  std::vector<int64_t> shape(x.dim(), 1);
  shape[0] = values.size(0);
  return values.to(x.device(), x.scalar_type()).view(shape);
}
}  // namespace

torch::Tensor diffuse(const DiffusionSchedule& s, const torch::Tensor& x_0, const torch::Tensor& k,
                      const torch::Tensor& noise) {
  auto ac = s.alphas_cumprod.index_select(0, k.to(torch::kCPU));
  return rows(ac.sqrt(), x_0) * x_0 + rows((1 - ac).sqrt(), x_0) * noise;
}

torch::Tensor ancestral_step(const DiffusionSchedule& s, int64_t k, const torch::Tensor& x_t,
                             const torch::Tensor& x0_hat, const torch::Tensor& noise) {
  const double beta = s.betas[k].item<double>(), ac = s.alphas_cumprod[k].item<double>();
  const double ac_prev = k > 0 ? s.alphas_cumprod[k - 1].item<double>() : 1.0;
  const double coef1 = beta * std::sqrt(ac_prev) / (1 - ac), coef2 = (1 - ac_prev) * std::sqrt(1 - beta) / (1 - ac);
  auto mean = coef1 * x0_hat + coef2 * x_t;
  if (k == 0) return mean;
  const double variance = beta * (1 - ac_prev) / (1 - ac);  // "fixed small": the posterior variance
  return mean + std::sqrt(variance) * noise;
}

namespace {

class RegenNetModel : public PartnerModel {
 public:
  RegenNetModel(Config config, RegenNet net, FeatureStats stats, int64_t step, torch::Device device)
      : config_(std::move(config)),
        net_(std::move(net)),
        stats_(std::move(stats)),
        step_(step),
        device_(device),
        full_(cosine_schedule()) {
    net_->to(device_);
    net_->eval();
  }
  const Config& config() const override { return config_; }
  int64_t step() const override { return step_; }
  std::string describe() const override {
    return "regennet baseline " + config_.name + " (diffusion, " + (config_.model.causal ? "online" : "offline") + ")";
  }
  // known: the actor [B,T,336] raw -> the reactor [B,T,336]: from noise, options.steps ancestral
  // steps on the respaced schedule, each predicting x0 from the current sample and the actor.
  torch::Tensor generate(const torch::Tensor& known, const torch::Tensor&, const GenerateOptions& g) const override {
    if (g.reverse)
      fail_field("reverse",
                 "the regennet baseline is conditioned on the actor: it cannot generate the actor from a reaction");
    if (g.guidance.active())
      fail_field("guidance", "the regennet baseline samples without guidance or beta: guidance none, beta 0");
    torch::NoGradGuard no_grad;
    auto net = net_;  // a handle: forward is not const
    const auto schedule = respace(full_, respaced_timesteps(full_.timesteps.size(), g.steps));
    auto actor = normalise(known.to(device_), stats_);
    auto x =
        torch::randn(actor.sizes(), torch::kFloat32).to(device_);  // the CPU generator: --seed reproduces on any device
    const int64_t B = actor.size(0);
    for (int64_t k = int64_t(schedule.timesteps.size()) - 1; k >= 0; --k) {
      auto t = torch::full({B}, double(schedule.timesteps[k]), torch::kFloat32);
      auto x0_hat = net->forward(x, actor, t);
      auto noise = k > 0 ? torch::randn(actor.sizes(), torch::kFloat32).to(device_) : torch::Tensor();
      x = ancestral_step(schedule, k, x, x0_hat, noise);
    }
    return denormalise(x, stats_).to(known.device());
  }

 private:
  Config config_;
  RegenNet net_;
  FeatureStats stats_;
  int64_t step_;
  torch::Device device_;
  DiffusionSchedule full_;
};

}  // namespace

std::unique_ptr<PartnerModel> make_regennet_model(const Config& config, RegenNet net, const FeatureStats& stats,
                                                  int64_t step, torch::Device device) {
  return std::make_unique<RegenNetModel>(config, std::move(net), stats, step, device);
}

}  // namespace arflow
