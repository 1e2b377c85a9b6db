// src/model: the network G (App. F), the diffusion baseline's network (ReGenNet's CMDM) and the
// recognizer's ST-GCN.
#include <set>

#include "arflow/config.h"
#include "arflow/errors.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/train.h"  // recognizer_preset
#include "baseline.h"
#include "row_ops.h"
#include "stgcn.h"
#include "token_pass.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;

namespace {
// Parameters of the paper config counted by hand from its shapes.
int64_t paper_parameter_count() {
  const int64_t d = 512, ff = 1024, D = 336, L = 8;
  const int64_t input = D * d + d, time = 2 * (d * d + d);
  const int64_t layer = (d * 3 * d + 3 * d) + (d * d + d) + (d * ff + ff) + (ff * d + d) + 2 * 2 * d;
  const int64_t heads = 2 * (d * D + D);  // x1_hat and x0_hat
  return input + time + L * layer + heads;
}
}  // namespace

TEST(Model, PaperConfigHasTheCountedParametersCloseToThePapers) {
  ARFlowNet net(config_preset("paper").model);
  EXPECT_EQ(net->parameter_count(), paper_parameter_count());
  EXPECT_EQ(net->parameter_count(), 17864864);  // the paper reports 17.87M
}

TEST(Model, WithoutTheX0HeadThePaperConfigHasOneHeadLess) {
  auto c = config_preset("paper").model;
  c.x0_head = false;
  ARFlowNet net(c);
  EXPECT_EQ(net->parameter_count(), paper_parameter_count() - (512 * 336 + 336));  // 17.69M
  auto p = net->forward(torch::randn({1, 3, kFeatureDim}), torch::tensor({0.5f}));
  EXPECT_TRUE(p.x1_hat.defined());
  EXPECT_FALSE(p.x0_hat.defined());
}

TEST(Model, KvCachedDecodingEqualsTheFullForward) {
  torch::manual_seed(2);
  auto c = config_preset("tiny").model;
  c.dropout = 0;
  c.num_classes = 3;
  ARFlowNet net(c);
  net->eval();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({2, 9, kFeatureDim}), t = torch::tensor({0.3f, 0.7f});
  auto labels = torch::tensor({1, -1}, torch::kLong);
  auto full = net->forward(x, t, labels);
  // One frame at a time, then chunks of 4 + 5.
  std::vector<KVCache> caches;
  std::vector<torch::Tensor> one_by_one;
  for (int64_t h = 0; h < 9; ++h)
    one_by_one.push_back(net->forward_cached(x.narrow(1, h, 1), t, labels, caches).x1_hat);
  EXPECT_LT(max_abs_diff(torch::cat(one_by_one, 1), full.x1_hat), 1e-5);
  EXPECT_EQ(caches.size(), size_t(c.layers));
  EXPECT_EQ(caches[0].length(), 10);  // z + 9 frames
  std::vector<KVCache> chunked;
  auto a = net->forward_cached(x.narrow(1, 0, 4), t, labels, chunked);
  auto b = net->forward_cached(x.narrow(1, 4, 5), t, labels, chunked);
  EXPECT_LT(max_abs_diff(torch::cat({a.x0_hat, b.x0_hat}, 1), full.x0_hat), 1e-5);
  c.causal = false;
  ARFlowNet offline(c);
  std::vector<KVCache> none, other;  // every incremental path refuses an offline model
  EXPECT_THROW(offline->forward_cached(x, t, labels, none), UserError);
  EXPECT_THROW(offline->prime(t, labels, none), UserError);
  EXPECT_THROW(offline->start_streams(t, labels, x, {&none, &other}), UserError);
  EXPECT_THROW(offline->forward_streams(x.narrow(1, 0, 1), {&caches, &chunked}),
               UserError);  // primed by the online net
}

// The frame-owner token (origin: either): owner 0 is the default, owner 1 changes the prediction,
// the incremental paths see it as forward() does, and a model without the token ignores it.
TEST(Model, TheFrameOwnerTokenChangesZAndReachesEveryPath) {
  torch::manual_seed(4);
  auto c = config_preset("tiny").model;
  c.dropout = 0;
  c.frame_owner_token = true;
  ARFlowNet net(c);
  net->eval();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({2, 5, kFeatureDim}), t = torch::tensor({0.3f, 0.7f});
  auto zeros = torch::zeros({2}, torch::kLong), mixed = torch::tensor({1, 0}, torch::kLong);
  auto plain = net->forward(x, t).x1_hat, owned = net->forward(x, t, {}, {}, mixed).x1_hat;
  EXPECT_TRUE(torch::equal(net->forward(x, t, {}, {}, zeros).x1_hat, plain));
  EXPECT_GT(max_abs_diff(owned[0], plain[0]), 1e-3);  // row 0 is owner 1
  EXPECT_LT(max_abs_diff(owned[1], plain[1]), 1e-6);
  std::vector<KVCache> caches;
  auto cached = net->forward_cached(x, t, {}, caches, mixed).x1_hat;
  EXPECT_LT(max_abs_diff(cached, owned), 1e-5);
  std::vector<KVCache> a, b;
  net->start_streams(t, {}, x, {&a, &b}, mixed);
  auto next = torch::randn({2, 1, kFeatureDim});
  auto streamed = net->forward_streams(next, {&a, &b}).x1_hat;
  auto whole = net->forward(torch::cat({x, next}, 1), t, {}, {}, mixed).x1_hat.narrow(1, 5, 1);
  EXPECT_LT(max_abs_diff(streamed, whole), 1e-5);
  EXPECT_THROW(net->forward(x, t, {}, {}, torch::tensor({2, 0}, torch::kLong)), UserError);
  c.frame_owner_token = false;
  ARFlowNet without(c);
  without->eval();
  EXPECT_TRUE(torch::equal(without->forward(x, t, {}, {}, mixed).x1_hat, without->forward(x, t).x1_hat));
  EXPECT_EQ(net->parameter_count() - without->parameter_count(), 2 * c.d_model);
}

TEST(Model, StreamsOfDifferentLengthsBatchedEqualEachStreamAlone) {
  // forward_streams runs one new frame of each of S streams at once (linear layers on all rows,
  // attention per stream against its own cache): each row must equal that stream's full forward.
  torch::manual_seed(5);
  auto c = config_preset("tiny").model;
  c.num_classes = 3;
  ARFlowNet net(c);
  net->eval();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({2, 7, kFeatureDim});
  auto t = torch::tensor({0.4f, 0.4f});
  auto labels = torch::tensor({2, -1}, torch::kLong);
  auto full = net->forward(x, t, labels).x1_hat;  // [2,7,336]
  std::vector<std::vector<KVCache>> caches(2);
  net->prime(t.narrow(0, 0, 1), labels.narrow(0, 0, 1), caches[0]);
  net->prime(t.narrow(0, 1, 1), labels.narrow(0, 1, 1), caches[1]);
  net->forward_cached(x.narrow(0, 0, 1).narrow(1, 0, 3), t.narrow(0, 0, 1), labels.narrow(0, 0, 1),
                      caches[0]);  // stream 0 is 3 frames ahead
  for (int64_t h = 0; h < 4; ++h) {
    auto rows = torch::cat({x.narrow(0, 0, 1).narrow(1, 3 + h, 1), x.narrow(0, 1, 1).narrow(1, h, 1)});  // [2,1,336]
    auto out = net->forward_streams(rows, {&caches[0], &caches[1]}).x1_hat;
    EXPECT_LT(max_abs_diff(out[0][0], full[0][3 + h]), 1e-5) << h;
    EXPECT_LT(max_abs_diff(out[1][0], full[1][h]), 1e-5) << h;
  }
  EXPECT_EQ(caches[0][0].length(), 8);  // z + 7 frames
  EXPECT_EQ(caches[1][0].length(), 5);
  // One stream alone goes through matrix-vector products (project): the same numbers.
  auto one = net->forward_streams(x.narrow(0, 1, 1).narrow(1, 4, 1), {&caches[1]}).x1_hat;
  EXPECT_LT(max_abs_diff(one[0][0], full[1][4]), 1e-5);
}

TEST(Model, RowsSharingAStreamAreItsNextTokensInOrder) {
  // Two rows of one stream in one forward_streams call: the second sees the first, as two frames
  // of forward_cached would (the streaming engine's catch-up of a next context).
  torch::manual_seed(8);
  ARFlowNet net(config_preset("tiny").model);
  net->eval();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({1, 5, kFeatureDim});
  auto t = torch::tensor({0.6f});
  auto full = net->forward(x, t).x1_hat;  // [1,5,336]
  std::vector<KVCache> caches, other;
  net->forward_cached(x.narrow(1, 0, 3), t, {}, caches);
  net->prime(t, {}, other);
  auto rows = torch::cat({x.narrow(1, 3, 1), x.narrow(1, 0, 1), x.narrow(1, 4, 1)});  // [3,1,336]
  auto out = net->forward_streams(rows, {&caches, &other, &caches}).x1_hat;
  EXPECT_LT(max_abs_diff(out[0][0], full[0][3]), 1e-5);
  EXPECT_LT(max_abs_diff(out[1][0], full[0][0]), 1e-5);
  EXPECT_LT(max_abs_diff(out[2][0], full[0][4]), 1e-5);
  EXPECT_EQ(caches[0].length(), 6);
}

namespace {
// x [R,in] rounded as quantize_activations rounds it, in its float32 steps (so that a value near a
// half step falls the same way): each row to `levels` steps of its largest entry -> float64.
torch::Tensor rounded_activations(const torch::Tensor& x, int levels) {
  auto top = x.abs().amax(1, true);
  auto q = torch::round(x * (float(levels) / top));
  return q.to(torch::kFloat64) * (top / float(levels)).to(torch::kFloat64);
}

// y = W x + b in float64 from the weight's int8 rounding and the activations' int16 rounding, or
// from the weight and the activations themselves: x [R,in] -> [R,out]
torch::Tensor reference_product(const torch::Tensor& w, const torch::Tensor& b, const torch::Tensor& x, bool int8) {
  auto weight = w.to(torch::kFloat64);
  auto input = x.to(torch::kFloat64);
  if (int8) {
    auto [q, scale] = quantize_rows(w);
    weight = q.to(torch::kFloat64) * scale.to(torch::kFloat64).unsqueeze(1);
    input = rounded_activations(x, activation_levels(x.size(1)));
  }
  return torch::matmul(input, weight.t()) + b.to(torch::kFloat64);
}
}  // namespace

TEST(Model, RowLinearEqualsAFloat64ProductForEveryRowCountAndBothFormats) {
  // 37 x 45: neither a multiple of 8 or 16 (the vector tails); 1..9 rows: one block, several, and sgemm's.
  torch::manual_seed(9);
  auto w = torch::randn({37, 45}), b = torch::randn({37});
  for (auto format : {WeightFormat::Fp32, WeightFormat::Int8}) {
    RowLinear linear(w, b, format);
    for (int64_t rows = 1; rows <= 9; ++rows) {
      auto x = torch::randn({rows, 45});
      auto y = torch::empty({rows, 37});
      linear.apply(x.data_ptr<float>(), rows, y.data_ptr<float>());
      EXPECT_LT(max_abs_diff(y, reference_product(w, b, x, format == WeightFormat::Int8)), 1e-4) << rows;
      if (format == WeightFormat::Int8) {  // the activations' rounding is seen
        auto [q, scale] = quantize_rows(w);
        auto rounded_weight = q.to(torch::kFloat64) * scale.to(torch::kFloat64).unsqueeze(1);
        EXPECT_GT(max_abs_diff(y, torch::matmul(x.to(torch::kFloat64), rounded_weight.t()) + b.to(torch::kFloat64)),
                  1e-5);
      }
    }
  }
  EXPECT_EQ(RowLinear(w, b, WeightFormat::Int8).bytes(), 37 * 45);
  EXPECT_EQ(RowLinear(w, b, WeightFormat::Fp32).bytes(), 4 * 37 * 45);
}

TEST(Model, Int16ActivationsRoundToTheirRowsLargestEntryAndLongRowsCannotOverflow) {
  torch::manual_seed(12);
  auto x = torch::randn({37});
  std::vector<int16_t> q(37);
  const float scale = quantize_activations(x.data_ptr<float>(), 37, 32767, q.data());
  EXPECT_FLOAT_EQ(scale, x.abs().max().item<float>() / 32767);
  auto expected = torch::round(x.to(torch::kFloat64) / double(scale)).to(torch::kInt64);
  int64_t largest = 0, off = 0;
  for (int i = 0; i < 37; ++i) {
    largest = std::max<int64_t>(largest, std::abs(q[i]));
    off = std::max<int64_t>(off, std::abs(q[i] - expected[i].item<int64_t>()));
  }
  EXPECT_EQ(largest, 32767);
  EXPECT_LE(off, 0);
  auto zeros = torch::zeros({20});
  EXPECT_EQ(quantize_activations(zeros.data_ptr<float>(), 20, 32767, q.data()), 0.0f);
  EXPECT_EQ(q[3], 0);
  auto tiny = torch::full({20}, 1e-40f);  // subnormal: levels / max overflows to inf
  tiny[5] = -1e-40f;
  EXPECT_EQ(quantize_activations(tiny.data_ptr<float>(), 20, 32767, q.data()), 0.0f);
  EXPECT_EQ(q[5], 0);
  EXPECT_EQ(q[19], 0);
  zeros[17] = std::numeric_limits<float>::quiet_NaN();  // past the vector part: the scalar tail
  EXPECT_TRUE(std::isnan(quantize_activations(zeros.data_ptr<float>(), 20, 32767, q.data())));
  zeros[17] = 0;
  zeros[2] = std::numeric_limits<float>::quiet_NaN();  // in the vector part
  EXPECT_TRUE(std::isnan(quantize_activations(zeros.data_ptr<float>(), 20, 32767, q.data())));
  // Every weight and activation at its largest: the total (1024 x 127 x 32767 > 2^31) is not
  // taken in int32, and a lane's share is; past 4128 entries the levels shrink so that it stays so.
  EXPECT_EQ(activation_levels(1024), 32767);
  EXPECT_LT(activation_levels(20000), 32767);
  for (int64_t n : {1024, 20000}) {
    EXPECT_LT(127.0 * activation_levels(n) * double((n + 7) / 8), 2147483648.0) << n;
    RowLinear ones(torch::ones({2, n}), torch::Tensor(), WeightFormat::Int8);
    auto x1 = torch::ones({1, n});
    auto y = torch::empty({1, 2});
    ones.apply(x1.data_ptr<float>(), 1, y.data_ptr<float>());
    EXPECT_NEAR(y[0][0].item<float>(), double(n), 1e-5 * n) << n;
  }
}

TEST(Model, GeluAndCachedAttentionEqualFloat64) {
  // 1003 values over [-9, 9] (the vector part, the tail, and erf's flat ends) against float64 erf.
  auto x = torch::linspace(-9, 9, 1003);
  auto y = x.clone();
  gelu(y.data_ptr<float>(), y.numel());
  auto x64 = x.to(torch::kFloat64);
  EXPECT_LT(max_abs_diff(y, 0.5 * x64 * (1 + torch::erf(x64 / std::sqrt(2.0)))), 2e-6);
  // One query of 2 heads against 13 cached tokens of a capacity of 16 (the softmax's vector part and
  // its tail; the scores four keys at a time and the last one alone), scores spread widely enough
  // that exp's range matters. Heads of 12 take the plain loops, 40 and 64 the vector path (40: a
  // block of 32 dimensions and one of 8).
  torch::manual_seed(13);
  for (const int64_t dh : {12, 40, 64}) {
    const int64_t heads = 2, capacity = 16, n = 13;
    auto q = torch::randn({heads * dh}) * 3, keys = torch::randn({heads, capacity, dh}),
         values = torch::randn({heads, capacity, dh});
    std::vector<float> scores(n);
    auto out = torch::empty({heads * dh});
    attend_cached(q.data_ptr<float>(), keys.data_ptr<float>(), values.data_ptr<float>(), heads, dh, capacity, n,
                  scores.data(), out.data_ptr<float>());
    auto k = keys.narrow(1, 0, n).to(torch::kFloat64), v = values.narrow(1, 0, n).to(torch::kFloat64);
    auto weights =
        torch::softmax(torch::matmul(k, q.to(torch::kFloat64).view({heads, dh, 1})) / std::sqrt(double(dh)), 1);
    auto expected = (weights * v).sum(1).reshape({heads * dh});  // [H,n,1] x [H,n,dh] -> [H*dh]
    EXPECT_LT(max_abs_diff(out, expected), 1e-5) << "head_dim " << dh;
  }
}

TEST(Model, Int8RoundingIsWithinHalfAStepAndRoundingAgainChangesNothing) {
  torch::manual_seed(10);
  auto w = torch::randn({6, 20});
  w[2].zero_();  // an all-zero row stays zero (no division by a zero scale)
  auto [q, scale] = quantize_rows(w);
  auto rounded = q.to(torch::kFloat32) * scale.unsqueeze(1);
  EXPECT_LE(((w - rounded).abs() - scale.unsqueeze(1) / 2).max().item<float>(), 1e-6);
  EXPECT_EQ(q.abs().amax(1)[0].item<int>(), 127);  // each row's largest weight uses the full range
  EXPECT_EQ(rounded[2].abs().max().item<float>(), 0);
  auto [q2, scale2] = quantize_rows(rounded);
  EXPECT_TRUE(torch::equal(q, q2));
  ARFlowNet net(config_preset("tiny").model);
  auto before = net->layers[0]->as<TransformerLayer>()->ff1->weight.clone();
  auto head = net->head->weight.clone();
  use_weight_format(*net, WeightFormat::Int8);
  auto after = net->layers[0]->as<TransformerLayer>()->ff1->weight;
  EXPECT_GT(max_abs_diff(before, after), 0);
  EXPECT_TRUE(torch::equal(quantize_rows(before).first, quantize_rows(after).first));
  EXPECT_TRUE(torch::equal(head, net->head->weight));  // the heads (and the input) stay fp32
  EXPECT_THROW(parse_weight_format("int4"), UserError);
}

TEST(Model, TokenPassEqualsForwardStreamsInBothFormats) {
  // An odd width (36, 3 heads of 12, ff 52: the vector tails), the x0 head, streams of different
  // lengths and two rows of one stream. fp32: the net's numbers; int8: the rounded net's.
  torch::manual_seed(11);
  auto c = config_preset("tiny").model;
  c.d_model = 36;
  c.heads = 3;
  c.ff = 52;
  for (auto format : {WeightFormat::Fp32, WeightFormat::Int8}) {
    ARFlowNet net(c);
    net->eval();
    torch::NoGradGuard no_grad;
    TokenPass pass(*net, format);
    use_weight_format(*net, format);  // the reference computes with the same rounded weights
    std::vector<std::vector<KVCache>> a(3), b(3);
    auto t = torch::tensor({0.2f, 0.5f, 0.9f});
    auto history = torch::randn({3, 4, kFeatureDim});
    net->start_streams(t, {}, history.narrow(1, 0, 4), {&a[0], &a[1], &a[2]});
    net->start_streams(t, {}, history.narrow(1, 0, 4), {&b[0], &b[1], &b[2]});
    for (auto& c0 : a[2]) c0.used = 2;  // stream 2 holds z and one frame
    for (auto& c0 : b[2]) c0.used = 2;
    for (int frame = 0; frame < 3; ++frame) {
      auto x = torch::randn({4, 1, kFeatureDim});
      auto mine = pass.forward(x, {&a[0], &a[1], &a[2], &a[1]});
      auto reference = net->forward_streams(x, {&b[0], &b[1], &b[2], &b[1]});
      EXPECT_LT(max_abs_diff(mine.x1_hat, reference.x1_hat), 1e-4) << frame;
      EXPECT_LT(max_abs_diff(mine.x0_hat, reference.x0_hat), 1e-4) << frame;
    }
    EXPECT_EQ(a[1][0].length(), b[1][0].length());
    EXPECT_EQ(a[2][0].length(), 5);  // 2 + 3 frames
    const int64_t ends = kFeatureDim * 36 + 2 * 36 * kFeatureDim, layers = 2 * (36 * 108 + 36 * 36 + 2 * 36 * 52);
    EXPECT_EQ(pass.weight_bytes(), 4 * ends + (format == WeightFormat::Int8 ? 1 : 4) * layers);  // int8: the layers
  }
}

TEST(Model, ProjectOfOneRowEqualsLinear) {
  torch::manual_seed(6);
  torch::nn::Linear linear(5, 3);
  auto x = torch::randn({1, 1, 5});
  EXPECT_EQ(project(linear, x).sizes(), (std::vector<int64_t>{1, 1, 3}));
  EXPECT_LT(max_abs_diff(project(linear, x), linear(x)), 1e-6);
  auto many = torch::randn({4, 5});
  EXPECT_LT(max_abs_diff(project(linear, many), linear(many)), 1e-6);
}

TEST(Model, PaddingFramesAreHiddenFromEveryTokenOffline) {
  torch::manual_seed(4);
  auto c = config_preset("tiny").model;
  c.dropout = 0;
  c.causal = false;
  ARFlowNet net(c);
  auto x = torch::randn({2, 8, kFeatureDim}), t = torch::rand({2});
  auto valid = torch::ones({2, 8}, torch::kBool);
  valid[0].narrow(0, 5, 3).fill_(false);  // sample 0: 5 real frames + 3 of padding
  auto other = x.clone();
  other[0].narrow(0, 5, 3).add_(torch::randn({3, kFeatureDim}) * 3);
  auto a = net->forward(x, t, {}, valid), b = net->forward(other, t, {}, valid);
  EXPECT_LT(max_abs_diff(a.x1_hat[0].narrow(0, 0, 5), b.x1_hat[0].narrow(0, 0, 5)), 1e-6);
  EXPECT_LT(max_abs_diff(a.x1_hat[1], b.x1_hat[1]), 1e-6);
  // The same clip cut to its 5 real frames gives the same output on them.
  auto cut = net->forward(x[0].narrow(0, 0, 5).unsqueeze(0), t.narrow(0, 0, 1));
  EXPECT_LT(max_abs_diff(cut.x1_hat[0], a.x1_hat[0].narrow(0, 0, 5)), 1e-5);
  // Without the mask the padding is seen.
  EXPECT_GT(
      max_abs_diff(net->forward(x, t).x1_hat[0].narrow(0, 0, 5), net->forward(other, t).x1_hat[0].narrow(0, 0, 5)),
      1e-4);
}

TEST(Model, OnlineOutputAtAFrameIgnoresLaterFramesOfflineDoesNot) {
  auto c = config_preset("tiny").model;
  c.dropout = 0;
  ARFlowNet online(c);
  c.causal = false;
  ARFlowNet offline(c);
  auto x = torch::randn({2, 12, kFeatureDim}), t = torch::rand({2});
  auto later = x.clone();
  later.narrow(1, 7, 5).add_(torch::randn({2, 5, kFeatureDim}));
  auto a = online->forward(x, t), b = online->forward(later, t);
  EXPECT_LT(max_abs_diff(a.x1_hat.narrow(1, 0, 7), b.x1_hat.narrow(1, 0, 7)), 1e-6);
  EXPECT_LT(max_abs_diff(a.x0_hat.narrow(1, 0, 7), b.x0_hat.narrow(1, 0, 7)), 1e-6);
  EXPECT_GT(max_abs_diff(a.x1_hat.narrow(1, 7, 5), b.x1_hat.narrow(1, 7, 5)), 1e-4);
  EXPECT_GT(
      max_abs_diff(offline->forward(x, t).x1_hat.narrow(1, 0, 7), offline->forward(later, t).x1_hat.narrow(1, 0, 7)),
      1e-4);
  EXPECT_EQ(a.x1_hat.sizes(), (std::vector<int64_t>{2, 12, kFeatureDim}));
}

TEST(Model, VPredictionHasOneHeadAndTimestepMatters) {
  auto c = config_preset("tiny").model;
  c.predict_v = true;
  c.dropout = 0;
  ARFlowNet net(c);
  auto x = torch::randn({1, 5, kFeatureDim});
  auto p = net->forward(x, torch::tensor({0.1f}));
  EXPECT_TRUE(p.v.defined());
  EXPECT_FALSE(p.x1_hat.defined());
  EXPECT_GT(max_abs_diff(p.v, net->forward(x, torch::tensor({0.9f})).v), 1e-4);
  EXPECT_THROW(net->forward(torch::randn({1, 400, kFeatureDim}), torch::tensor({0.1f})), UserError);  // > max_frames
}

// ---------------------------------------------------------------- the diffusion baseline's network

TEST(Baseline, PaperConfigCountsReGenNetsParameters) {
  // ReGenNet's CMDM (d = 512, 8 decoder layers, ff 1024, concat fusion), measured with its code:
  // 26,803,024 (docs/benchmarks.md). And the closed form for any size: two input projections,
  // the fusion, the timestep MLP, per layer self- and cross-attention 2 (4d^2 + 4d), the FFN and
  // three LayerNorms, the output projection.
  EXPECT_EQ(RegenNet(config_preset("paper").model)->parameter_count(), 26803024);
  for (const char* preset : {"tiny", "small", "paper"}) {
    const auto m = config_preset(preset).model;
    const int64_t d = m.d_model, F = 336;
    const int64_t count = 2 * (F * d + d) + (2 * d * d + d) + 2 * (d * d + d) + (d * F + F) +
                          m.layers * (2 * (4 * d * d + 4 * d) + (d * m.ff + m.ff) + (m.ff * d + d) + 6 * d);
    EXPECT_EQ(RegenNet(m)->parameter_count(), count) << preset;
  }
}

TEST(Baseline, OnlineNetworkSeesThePastTheActorAndTheTimestep) {
  torch::manual_seed(1);
  RegenNet net(config_preset("tiny").model);
  net->eval();
  torch::NoGradGuard no_grad;
  auto x_t = torch::randn({2, 10, 336}), actor = torch::randn({2, 10, 336}), t = torch::tensor({10.0, 500.0});
  auto out = net->forward(x_t, actor, t);
  ASSERT_EQ(out.sizes(), x_t.sizes());
  auto later = actor.clone();
  later.narrow(1, 6, 4) += 1;
  auto changed = net->forward(x_t, later, t);
  EXPECT_LT((changed.narrow(1, 0, 6) - out.narrow(1, 0, 6)).abs().max().item<float>(), 1e-6);  // causal
  EXPECT_GT((changed.narrow(1, 6, 4) - out.narrow(1, 6, 4)).abs().max().item<float>(), 1e-4);  // the actor counts
  EXPECT_GT((net->forward(x_t, actor, torch::tensor({11.0, 500.0}))[0] - out[0]).abs().max().item<float>(), 1e-5);
}

// ---------------------------------------------------------------- the recognizer's network (ST-GCN)

TEST(Recognizer, PartitionGraphIsTheSpatialStrategyWithHopsCappedAtOne) {
  auto A = stgcn_partition_graph();
  ASSERT_EQ(A.sizes(), (std::vector<int64_t>{3, 56, 56}));
  auto columns = A.sum(torch::IntArrayRef{0, 1});
  EXPECT_LT((columns - 1).abs().max().item<float>(), 1e-6);  // every node averages its neighbourhood
  // Degrees (self included): pelvis 5 (itself, both hips, spine1, translation), wrists 7, leaves 2.
  EXPECT_NEAR(A[0][0][0].item<float>(), 1.0 / 5, 1e-7);
  EXPECT_NEAR(A[0][20][20].item<float>(), 1.0 / 7, 1e-7);
  EXPECT_NEAR(A[0][55][55].item<float>(), 1.0 / 2, 1e-7);
  EXPECT_NEAR(A[1][0][55].item<float>() + A[2][0][55].item<float>(), 1.0 / 2,
              1e-7);  // translation node: joined to the root
  for (int v = 1; v < 55; ++v) EXPECT_EQ(A.select(1, v).select(1, 55).sum().item<float>(), 0.0f) << v;
  // Subset 2 (neighbours nearer the root): only the root's and its children's edges, because two
  // hops from the root is already "infinitely" far with max_hop = 1 (ReGenNet's Graph).
  auto further = A[2].nonzero();
  std::set<std::pair<int64_t, int64_t>> got;
  for (int64_t i = 0; i < further.size(0); ++i)
    got.insert({further[i][0].item<int64_t>(), further[i][1].item<int64_t>()});
  const std::set<std::pair<int64_t, int64_t>> expected = {{0, 1}, {0, 2}, {0, 3}, {0, 55}, {1, 4}, {2, 5}, {3, 6}};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(A[1].nonzero().size(0), 103);
  EXPECT_EQ(A[0].nonzero().size(0), 56);
}

TEST(Recognizer, ParameterCountIsFixedByWidthAndClasses) {
  // Counted independently: per block gcn (in*3out + 3out), BN 2out, tcn (9 out^2 + out), BN 2out,
  // residual projection (in*out + out + 2out); 10 edge importances 3x56x56; data_bn 2x672;
  // classifier width*C + C.
  auto count = [](int64_t width, int64_t classes) {
    const int64_t q = width / 4, h = width / 2;
    const int64_t spec[10][3] = {{6, q, 0}, {q, q, 0}, {q, q, 0},     {q, q, 0},         {q, h, 1},
                                 {h, h, 0}, {h, h, 0}, {h, width, 1}, {width, width, 0}, {width, width, 0}};
    int64_t n = 2 * 672 + 10 * 3 * 56 * 56 + width * classes + classes;
    for (const auto& s : spec) {
      const int64_t in = s[0], out = s[1];
      n += in * 3 * out + 3 * out + 2 * out + 9 * out * out + out + 2 * out;
      if (s[2]) n += in * out + out + 2 * out;
    }
    return n;
  };
  EXPECT_EQ(count(256, 26), 3167194);  // ReGenNet's evaluator on NTU120-AS (hand count of its stgcn.py)
  for (auto [width, classes] : {std::pair<int64_t, int64_t>{256, 26}, {256, 8}, {64, 10}, {16, 2}})
    EXPECT_EQ(STGCN(classes, width)->parameter_count(), count(width, classes)) << width << " " << classes;
  EXPECT_THROW(STGCN(10, 30), UserError);
}

// A recognizer that sees the reactor alone (model.sees reactor) gives the same output whatever the
// actor does, and follows the reactor; the pair recognizer follows both.
TEST(Recognizer, OneThatSeesTheReactorAloneIgnoresTheActor) {
  torch::manual_seed(4);
  ModelConfig m;
  m.num_classes = 3;
  m.d_model = 16;
  m.input_variance_floor = 0.01;
  m.sees = "reactor";
  auto alone = make_stgcn(m);
  m.sees = "pair";
  auto pair = make_stgcn(m);
  alone->eval();
  pair->eval();
  torch::NoGradGuard no_grad;
  auto actor = torch::randn({2, 9, kFeatureDim}), other_actor = torch::randn({2, 9, kFeatureDim});
  auto reactor = torch::randn({2, 9, kFeatureDim}), other_reactor = torch::randn({2, 9, kFeatureDim});
  EXPECT_TRUE(torch::equal(alone->forward(actor, reactor).logits, alone->forward(other_actor, reactor).logits));
  EXPECT_FALSE(torch::allclose(alone->forward(actor, reactor).logits, alone->forward(actor, other_reactor).logits));
  EXPECT_FALSE(torch::allclose(pair->forward(actor, reactor).logits, pair->forward(other_actor, reactor).logits));
  m.sees = "actor";
  auto actor_alone = make_stgcn(m);
  actor_alone->eval();
  EXPECT_TRUE(
      torch::equal(actor_alone->forward(actor, reactor).logits, actor_alone->forward(actor, other_reactor).logits));
}

TEST(Recognizer, GraphConvolutionEqualsOneConvolutionThenTheContraction) {
  // The block runs the 3 subsets one at a time; ReGenNet runs one conv to 3 x out channels and
  // einsum('nkctv,kvw->nctw'). Same weights, same numbers.
  torch::manual_seed(3);
  STGCNBlock block(6, 8, 1, STGCNBlockImpl::Residual::None);
  block->eval();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({2, 6, 5, 56}), graph = stgcn_partition_graph() * (1 + torch::rand({3, 56, 56}));
  auto h = block->gcn->forward(x).view({2, 3, 8, 5, 56});
  h = torch::einsum("nkctv,kvw->nctw", {h, graph});
  auto expected = torch::relu(block->bn2->forward(block->tcn->forward(torch::relu(block->bn1->forward(h)))));
  EXPECT_LT((block->forward(x, graph) - expected).abs().max().item<float>(), 1e-5);
}

TEST(Recognizer, FeaturesDependOnBothPersonsAndNotOnTheBatch) {
  torch::manual_seed(4);
  STGCN net(5, 16);
  net->eval();
  torch::NoGradGuard no_grad;
  auto x_0 = torch::randn({3, 12, 336}), x_1 = torch::randn({3, 12, 336});
  auto out = net->forward(x_0, x_1);
  ASSERT_EQ(out.features.sizes(), (std::vector<int64_t>{3, 16}));
  ASSERT_EQ(out.logits.sizes(), (std::vector<int64_t>{3, 5}));
  auto other = x_1.clone();
  other[0] += 0.5;
  auto changed = net->forward(x_0, other);
  EXPECT_GT((changed.features[0] - out.features[0]).abs().max().item<float>(), 1e-4);  // the reactor counts
  EXPECT_LT((changed.features[1] - out.features[1]).abs().max().item<float>(), 1e-6);  // rows are independent (eval BN)
  auto moved = x_0.clone();
  moved[1] += 0.5;
  EXPECT_GT((net->forward(moved, x_1).features[1] - out.features[1]).abs().max().item<float>(), 1e-4);  // the actor too
  auto alone = net->forward(x_0.narrow(0, 2, 1), x_1.narrow(0, 2, 1));
  EXPECT_LT((alone.features[0] - out.features[2]).abs().max().item<float>(), 1e-5);
  EXPECT_EQ(net->forward(torch::randn({1, 7, 336}), torch::randn({1, 7, 336})).features.size(1), 16);  // any length
  EXPECT_THROW(net->forward(x_0, torch::randn({3, 12, 335})), UserError);
}

TEST(Recognizer, TheInputVarianceFloorBoundsWhatAChannelThatNeverMovesCanDo) {
  EXPECT_EQ(recognizer_preset("small").model.input_variance_floor, 0.01);
  auto old = to_json(recognizer_preset("tiny"));
  old["model"].erase("input_variance_floor");  // a recognizer trained before the field: ReGenNet's
  EXPECT_EQ(config_from_json(old, "old run").model.input_variance_floor, 1e-5);
  // Two nets with the same weights whose input statistics say no channel ever moved (variance 1e-8):
  // a 1e-3 deviation moves the features far more under ReGenNet's floor than under ours.
  torch::manual_seed(8);
  STGCN regennet(3, 16, 1e-5), ours(3, 16, 0.01);
  torch::NoGradGuard no_grad;
  auto a = regennet->named_parameters(), b = ours->named_parameters();
  for (const auto& p : a) b[p.key()].copy_(p.value());
  for (auto* net : {&regennet, &ours}) {
    (*net)->data_bn->running_var.fill_(1e-8);
    (*net)->eval();
  }
  EXPECT_EQ(ours->data_bn->options.eps(), 0.01);
  auto x = torch::zeros({1, 8, 336}), nudged = x + 1e-3;
  auto change = [&](STGCN& net) {
    return (net->forward(x, nudged).features - net->forward(x, x).features).abs().max().item<double>();
  };
  EXPECT_GT(change(regennet), 10 * change(ours));
}

// hashed_dropout (model.h): the share dropped is p, the kept are scaled by 1/(1 - p), the mask is
// the gradient, torch::manual_seed reproduces it, and outside training it is the identity.
TEST(Dropout, HashedDropsTheShareItIsGivenReproduciblyAndItsGradientIsTheMask) {
  const double p = 0.1;
  auto x = torch::rand({1000, 1003}) + 0.5;  // no zeros of its own; an odd count
  torch::manual_seed(5);
  auto y = hashed_dropout(x, p, true);
  const double dropped = (y == 0).to(torch::kFloat64).mean().item<double>();
  EXPECT_NEAR(dropped, p, 0.002);  // 1e6 draws: 3 standard errors are 0.001
  auto kept = y != 0;
  EXPECT_LT((y.masked_select(kept) - x.masked_select(kept) / (1 - p)).abs().max().item<float>(), 1e-6);
  torch::manual_seed(5);
  EXPECT_TRUE(torch::equal(hashed_dropout(x, p, true), y));
  EXPECT_FALSE(torch::equal(hashed_dropout(x, p, true), y));  // the generator moved on
  // Each row's pattern differs from the next (no period in the hash along the tensor).
  EXPECT_FALSE(torch::equal(y[0] == 0, y[1] == 0));
  auto leaf = x.clone().requires_grad_(true);
  torch::manual_seed(6);
  auto z = hashed_dropout(leaf, p, true);
  z.sum().backward();
  EXPECT_TRUE(torch::equal(leaf.grad() == 0, z == 0));
  EXPECT_LT((leaf.grad().masked_select(z != 0) - 1 / (1 - p)).abs().max().item<float>(), 1e-6);
  EXPECT_TRUE(hashed_dropout(x, p, false).is_same(x));
  EXPECT_TRUE(hashed_dropout(x, 0, true).is_same(x));
}
