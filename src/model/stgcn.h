#pragma once
// ReGenNet's two-person ST-GCN, the network of the paper's action recognizer (section 4.1, App. H;
// its eval/a2m/recognition/models/stgcn.py; docs/evaluation.md says what we follow and where we
// differ). Trained as the method "stgcn" (train.h: make_recognizer_method), used read-only through
// Recognizer (recognizer.h).
#include <cstdint>
#include <vector>

#include <torch/torch.h>

#include "arflow/config.h"
#include "arflow/prediction.h"

namespace arflow {

// The spatial-partition graph of ST-GCN (Yan et al. 2018) on the 56 nodes of a frame: the SMPL-X
// kinematic tree (kParents) plus node 55, the translation row, joined to the root (node 0),
// centre node 0, hop distances capped at max_hop = 1 (so, as in ReGenNet's Graph, a node two or
// more hops from the root is "infinitely" far and its edges all fall in the root/centripetal
// subset), each column normalised by the node's degree. -> [3,56,56] float32: A[k][v][w] is the
// weight of node v in node w's subset k (0: w itself; 1: neighbours v at least as far from the
// root as w; 2: neighbours nearer the root). Each column of A[0]+A[1]+A[2] sums to 1.
torch::Tensor stgcn_partition_graph();

// One ST-GCN block: a graph convolution (1x1 conv to 3 subsets x out channels, summed over the
// partition) -> BN -> ReLU -> temporal conv (kernel 9, stride) -> BN, plus the residual (none,
// identity, or 1x1 conv + BN), then ReLU.
struct STGCNBlockImpl : torch::nn::Module {
  enum class Residual { None, Identity, Projection };
  STGCNBlockImpl(int64_t in, int64_t out, int64_t stride, Residual residual);
  // x: [N,in,T,56], graph: [3,56,56] (partition x edge importance) -> [N,out,ceil(T/stride),56]
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& graph);
  torch::nn::Conv2d gcn{nullptr}, tcn{nullptr}, res_conv{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, res_bn{nullptr};
  Residual residual;
  int64_t out_channels;
};
TORCH_MODULE(STGCNBlock);

// ReGenNet's evaluator: input BatchNorm over (person, node, channel) = 672 channels, dividing by
// sqrt(variance + input_variance_floor) (ReGenNet's: 1e-5; see config.h); 10 blocks of
// width/4 x 4, width/2 x 3 (the first stride 2), width x 3 (the first stride 2), the first without
// residual; a learnable edge importance [3,56,56] per block; average pooling over time and nodes,
// the mean over the 2 persons, a 1x1 classifier. ReGenNet's width is 256 (config paper).
struct STGCNImpl : torch::nn::Module {
  // blanked: the person (0 actor, 1 reactor) whose features are replaced by zeros, so that the
  // class is read from the other alone; -1 none (ReGenNet's).
  STGCNImpl(int64_t num_classes, int64_t width, double input_variance_floor = 1e-5, int blanked = -1);
  // x_0, x_1: [N,T,336] features of the actor and the reactor (6D rotations, translation row
  // [t - origin, 0,0,0] with the origin the actor's first-frame root translation), any T >= 1.
  Recognition forward(const torch::Tensor& x_0, const torch::Tensor& x_1);
  int blanked = -1;
  int64_t parameter_count() const;
  torch::nn::BatchNorm1d data_bn{nullptr};
  torch::nn::ModuleList blocks{nullptr};
  std::vector<torch::Tensor> edge_importance;  // 10 x [3,56,56]
  torch::nn::Conv2d fcn{nullptr};
  torch::Tensor graph;  // [3,56,56] buffer
};
TORCH_MODULE(STGCN);

// The recognizer a config describes (model.num_classes, d_model, input_variance_floor, sees).
STGCN make_stgcn(const ModelConfig& model);

}  // namespace arflow
