// ReGenNet's two-person ST-GCN (stgcn.h).
#include "stgcn.h"

#include <limits>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"

namespace arflow {

namespace {
constexpr int64_t kSubsets = 3, kPersons = 2, kChannels = 6, kTemporalKernel = 9;
}

torch::Tensor stgcn_partition_graph() {
  constexpr int V = kNumRows, center = 0, max_hop = 1;
  std::vector<std::vector<int>> adjacent(V, std::vector<int>(V, 0));
  for (int v = 0; v < V; ++v) adjacent[v][v] = 1;
  auto join = [&](int a, int b) { adjacent[a][b] = adjacent[b][a] = 1; };
  for (int j = 1; j < kNumJoints; ++j) join(kParents[j], j);
  join(0, kNumRows - 1);  // the translation row hangs off the root
  // Hop distances up to max_hop (beyond: "infinite", as Graph.get_hop_distance).
  const int inf = std::numeric_limits<int>::max();
  std::vector<std::vector<int>> hop(V, std::vector<int>(V, inf));
  for (int v = 0; v < V; ++v) hop[v][v] = 0;
  for (int d = 1; d <= max_hop; ++d)
    for (int a = 0; a < V; ++a)
      for (int b = 0; b < V; ++b)
        if (hop[a][b] == inf)
          for (int c = 0; c < V; ++c)
            if (hop[a][c] == d - 1 && adjacent[c][b] && c != b) hop[a][b] = d;
  std::vector<double> degree(V, 0);  // column sums of the adjacency within max_hop, self included
  for (int v = 0; v < V; ++v)
    for (int w = 0; w < V; ++w) degree[w] += hop[v][w] <= max_hop;
  auto A = torch::zeros({kSubsets, V, V}, torch::kFloat32);
  auto a = A.accessor<float, 3>();
  for (int v = 0; v < V; ++v)
    for (int w = 0; w < V; ++w) {
      if (hop[v][w] > max_hop) continue;
      const float weight = static_cast<float>(1.0 / degree[w]);
      if (hop[v][w] == 0)
        a[0][v][w] = weight;
      else if (hop[v][center] >= hop[w][center])
        a[1][v][w] = weight;  // v as far from the root as w, or further
      else
        a[2][v][w] = weight;
    }
  return A;
}

STGCNBlockImpl::STGCNBlockImpl(int64_t in, int64_t out, int64_t stride, Residual residual_kind)
    : residual(residual_kind), out_channels(out) {
  namespace nn = torch::nn;
  gcn = register_module("gcn", nn::Conv2d(nn::Conv2dOptions(in, kSubsets * out, 1)));
  bn1 = register_module("bn1", nn::BatchNorm2d(out));
  tcn = register_module("tcn", nn::Conv2d(nn::Conv2dOptions(out, out, {kTemporalKernel, 1})
                                              .stride({stride, 1})
                                              .padding({(kTemporalKernel - 1) / 2, 0})));
  bn2 = register_module("bn2", nn::BatchNorm2d(out));
  if (residual == Residual::Projection) {
    res_conv = register_module("res_conv", nn::Conv2d(nn::Conv2dOptions(in, out, 1).stride({stride, 1})));
    res_bn = register_module("res_bn", nn::BatchNorm2d(out));
  }
}

torch::Tensor STGCNBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& graph) {
  // The graph convolution, sum_k (W_k x + b_k) A_k, one subset at a time: the same numbers as one
  // conv to 3 x out channels then a contraction with A (ReGenNet), without the 3x larger tensor
  // (at batch 64 it is past glibc's 32 MB mmap threshold, so every step page-faults it in anew).
  torch::Tensor h;
  for (int64_t k = 0; k < kSubsets; ++k) {
    auto part = torch::conv2d(x, gcn->weight.narrow(0, k * out_channels, out_channels),
                              gcn->bias.narrow(0, k * out_channels, out_channels));
    part = torch::matmul(part, graph[k]);  // [N,out,T,V] x [V,V]: each node w sums its neighbours v
    h = k == 0 ? part : h + part;
  }
  h = bn2->forward(tcn->forward(torch::relu(bn1->forward(h))));
  if (residual == Residual::Identity) h = h + x;
  if (residual == Residual::Projection) h = h + res_bn->forward(res_conv->forward(x));
  return torch::relu(h);
}

STGCNImpl::STGCNImpl(int64_t num_classes, int64_t width, double input_variance_floor, int blanked_person)
    : blanked(blanked_person) {
  if (num_classes < 1 || width < 4 || width % 4 != 0)
    fail("stgcn", "needs at least 1 class and a width divisible by 4, got " + std::to_string(num_classes) +
                      " classes, width " + std::to_string(width));
  data_bn = register_module(
      "data_bn",
      torch::nn::BatchNorm1d(torch::nn::BatchNormOptions(kPersons * kNumRows * kChannels).eps(input_variance_floor)));
  blocks = register_module("blocks", torch::nn::ModuleList());
  using R = STGCNBlockImpl::Residual;
  struct Spec {
    int64_t in, out, stride;
    R residual;
  };
  const int64_t q = width / 4, h = width / 2;
  const Spec specs[] = {{kChannels, q, 1, R::None},    {q, q, 1, R::Identity},       {q, q, 1, R::Identity},
                        {q, q, 1, R::Identity},        {q, h, 2, R::Projection},     {h, h, 1, R::Identity},
                        {h, h, 1, R::Identity},        {h, width, 2, R::Projection}, {width, width, 1, R::Identity},
                        {width, width, 1, R::Identity}};
  for (size_t i = 0; i < std::size(specs); ++i) {
    const auto& s = specs[i];
    blocks->push_back(STGCNBlock(s.in, s.out, s.stride, s.residual));
    edge_importance.push_back(
        register_parameter("edge_importance_" + std::to_string(i), torch::ones({kSubsets, kNumRows, kNumRows})));
  }
  fcn = register_module("fcn", torch::nn::Conv2d(torch::nn::Conv2dOptions(width, num_classes, 1)));
  graph = register_buffer("graph", stgcn_partition_graph());
}

Recognition STGCNImpl::forward(const torch::Tensor& x_0, const torch::Tensor& x_1) {
  const int64_t N = x_0.size(0), T = x_0.size(1), V = kNumRows, C = kChannels;
  if (x_0.sizes() != x_1.sizes() || x_0.dim() != 3 || x_0.size(2) != kFeatureDim)
    fail("stgcn",
         "expects two [N,T,336] feature tensors, got " + c10::str(x_0.sizes()) + " and " + c10::str(x_1.sizes()));
  auto blank = [&](const torch::Tensor& x, int person) { return blanked == person ? torch::zeros_like(x) : x; };
  auto x = torch::stack({blank(x_0, 0), blank(x_1, 1)}, 1).view({N, kPersons, T, V, C});
  x = x.permute({0, 1, 3, 4, 2}).reshape({N, kPersons * V * C, T});  // BN channel = (person, node, channel)
  x = data_bn->forward(x).view({N, kPersons, V, C, T}).permute({0, 1, 3, 4, 2}).reshape({N * kPersons, C, T, V});
  for (size_t i = 0; i < blocks->size(); ++i)
    x = blocks[i]->as<STGCNBlockImpl>()->forward(x, graph * edge_importance[i]);
  auto pooled = x.mean({2, 3}).view({N, kPersons, -1}).mean(1);  // [N,width]
  auto logits = fcn->forward(pooled.unsqueeze(-1).unsqueeze(-1)).flatten(1);
  return {pooled, logits};
}

int64_t STGCNImpl::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n;
}

STGCN make_stgcn(const ModelConfig& m) {
  const int blanked = m.sees == "actor" ? 1 : m.sees == "reactor" ? 0 : -1;  // the person it does not see
  return STGCN(m.num_classes, m.d_model, m.input_variance_floor, blanked);
}

}  // namespace arflow
