#include "arflow/loader.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>

#include "arflow/errors.h"

namespace arflow {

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

// Batches b, b+1, ... made ahead by one thread, `ahead` at most; take() hands them out in order
// and rethrows what making one threw.
class BatchLoader::Prefetcher {
 public:
  Prefetcher(std::function<Batch(int64_t)> make, int64_t first, int ahead)
      : make_(std::move(make)), ahead_(ahead), worker_([this, first] { produce(first); }) {}
  ~Prefetcher() {
    stop_ = true;
    cv_.notify_all();
    worker_.join();
  }
  Batch take() {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return !ready_.empty() || error_; });
    if (ready_.empty() && error_) std::rethrow_exception(error_);
    Batch batch = std::move(ready_.front());
    ready_.pop_front();
    cv_.notify_all();
    return batch;
  }

 private:
  void produce(int64_t b) {
    while (!stop_) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [&] { return stop_ || static_cast<int>(ready_.size()) < ahead_; });
        if (stop_) return;
      }
      try {
        Batch batch = make_(b);
        std::lock_guard<std::mutex> lock(mutex_);
        ready_.push_back(std::move(batch));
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

  std::function<Batch(int64_t)> make_;
  int ahead_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Batch> ready_;
  std::exception_ptr error_;
  std::atomic<bool> stop_{false};
  std::thread worker_;  // last: it starts once the members it uses exist
};

BatchLoader::BatchLoader(const MotionDataset& data, LoaderOptions options, int64_t first_batch)
    : data_(data), options_(options), next_batch_(first_batch) {
  if (data_.size() == 0) fail("loader", "empty dataset");
  if (options_.batch_size < 1) fail("loader", "batch size must be >= 1");
  if (options_.shards < 1 || options_.shard < 0 || options_.shard >= options_.shards)
    fail("loader", "shard " + std::to_string(options_.shard) + " of " + std::to_string(options_.shards));
  if (options_.batch_size % options_.shards != 0)
    fail_field("batch", "the batch of " + std::to_string(options_.batch_size) + " cannot be split evenly over " +
                            std::to_string(options_.shards) + " processes (give a multiple of the process count)");
  if (options_.prefetch > 0)
    prefetcher_ = std::make_unique<Prefetcher>([this](int64_t b) { return make(b); }, next_batch_, options_.prefetch);
}

BatchLoader::~BatchLoader() = default;

int64_t BatchLoader::batches_per_epoch() const {
  return (data_.size() + options_.batch_size - 1) / options_.batch_size;
}

Batch BatchLoader::make(int64_t b) const {
  const int64_t n = data_.size(), B = options_.batch_size, F = options_.clip_frames;
  const int64_t local = B / options_.shards, first = options_.shard * local;
  std::vector<torch::Tensor> x0(local), x1(local), frames(local);
  auto labels = torch::empty({local}, torch::kLong), lengths = torch::empty({local}, torch::kLong);
  auto seeds = torch::empty({local}, torch::kLong), owners = torch::zeros({local}, torch::kLong);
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
    owners[s] = origin_from_x1 ? 1 : 0;
    lengths[s] = c.length;
    seeds[s] = static_cast<int64_t>(mix_seeds(options_.seed ^ 0x5EED, static_cast<uint64_t>(item)));
    mask[s].narrow(0, 0, c.length).fill_(true);
    local_frames += c.length;
  }
  Batch batch{torch::stack(x0), torch::stack(x1), labels, lengths, mask, torch::stack(frames), seeds, owners};
  batch.sample_share = double(local) / double(B);
  batch.frame_share = double(local_frames) / double(std::max<int64_t>(global_frames, 1));
  return batch;
}

Batch BatchLoader::next() {
  if (!prefetcher_) return make(next_batch_++);
  Batch batch = prefetcher_->take();
  ++next_batch_;
  return batch;
}

}  // namespace arflow
