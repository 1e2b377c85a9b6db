// The streaming reaction engine (stream.h): exact against offline sampling, batched sessions,
// bounded context, seeded beta, refusals, and the frame formats of `arflow stream`.
#include <gtest/gtest.h>

#include "arflow/errors.h"
#include "arflow/generate.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/stream.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;
using arflow::testing::motion_diff;
using arflow::testing::random_axis_angle;

namespace {

// A randomly initialised tiny online model with statistics of the scale of real features.
ARFlowRun tiny_run(uint64_t seed = 1, int max_frames = 300) {
  torch::manual_seed(seed);
  ARFlowRun run;
  run.config = config_preset("tiny");
  run.config.model.max_frames = max_frames;
  run.net = std::make_shared<ARFlowNetImpl>(run.config.model);
  run.net->eval();
  run.stats = {torch::zeros({kFeatureDim}), torch::full({kFeatureDim}, 0.5f)};
  return run;
}

// A person moving smoothly: [T,56,3] axis-angle rotations and a walking root.
torch::Tensor moving_person(int64_t T, uint64_t seed) {
  torch::manual_seed(seed);
  auto base = random_axis_angle(kNumRows, 0.4, torch::kFloat32).reshape({1, kNumRows, 3});
  auto drift = random_axis_angle(kNumRows, 0.02, torch::kFloat32).reshape({1, kNumRows, 3});
  auto steps = torch::arange(T, torch::kFloat32).reshape({T, 1, 1});
  auto person = base + steps * drift;
  person.select(1, kNumRows - 1).copy_(torch::stack({0.02f * torch::arange(T, torch::kFloat32) + 1.0f,
                                                     torch::full({T}, 0.9f), torch::full({T}, 2.0f)}, 1));
  return person;
}

// Offline generation of the partner of `person` [T,56,3] -> [T,56,3].
torch::Tensor offline(const ARFlowRun& run, const torch::Tensor& person, const GenerateOptions& g) {
  auto model = make_arflow_model(run.config, run.net, run.stats, 0, run.device);
  return generate_partner(*model, person, 1, g)[0];
}

// The stream's frames for `person` [T,56,3] -> [T,56,3].
torch::Tensor streamed(Reactor& r, const torch::Tensor& person) {
  std::vector<torch::Tensor> out;
  for (int64_t h = 0; h < person.size(0); ++h) out.push_back(r.push(person[h]));
  return torch::stack(out);
}

StreamOptions with(GenerateOptions g, int64_t context = 0, uint64_t seed = 0) {
  StreamOptions o;
  o.generate = std::move(g);
  o.context = context;
  o.seed = seed;
  return o;
}

GenerateOptions re_guid() {
  GenerateOptions g;
  g.guidance.kind = GuidanceKind::ReGuid;
  g.guidance.zeta = 20;  // 2 m: every frame is in reach, so the push acts everywhere
  g.guidance.beta = 0;
  return g;
}

}  // namespace

TEST(Stream, EqualsOfflineSamplingUnguided) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto actor = moving_person(20, 2);
  GenerateOptions g;
  Reactor r(engine, with(g));
  auto s = streamed(r, actor);
  EXPECT_LT(motion_diff(s, offline(engine->run(), actor, g)), 1e-4);
  EXPECT_EQ(r.frames(), 20);
  EXPECT_EQ(r.context_frames(), 20);
}

TEST(Stream, EqualsOfflineSamplingWithReGuid) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto actor = moving_person(16, 3);
  Reactor guided(engine, with(re_guid()));
  auto s = streamed(guided, actor);
  EXPECT_LT(motion_diff(s, offline(engine->run(), actor, re_guid())), 1e-4);
  // ... and the guidance did something (else the test would not test it).
  EXPECT_GT(motion_diff(s, offline(engine->run(), actor, GenerateOptions{})), 1e-2);
}

TEST(Stream, EqualsOfflineInReverseForOtherStepCounts) {
  auto engine = std::make_shared<StreamEngine>(tiny_run(4));
  auto reactor = moving_person(10, 5);
  for (int steps : {1, 3}) {
    GenerateOptions g;
    g.reverse = true;
    g.steps = steps;
    Reactor r(engine, with(g));
    EXPECT_LT(motion_diff(streamed(r, reactor), offline(engine->run(), reactor, g)), 1e-4) << steps;
  }
}

TEST(Stream, PushBatchEqualsEachSessionAlone) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto a = moving_person(9, 6), b = moving_person(6, 7), c = moving_person(6, 8);
  Reactor ra(engine, with(re_guid())), rb(engine, with(re_guid())), rc(engine, with(re_guid()));
  std::vector<torch::Tensor> out_a;
  for (int h = 0; h < 3; ++h) out_a.push_back(ra.push(a[h]));  // a is 3 frames ahead of b and c
  std::vector<torch::Tensor> out_b, out_c;
  for (int h = 0; h < 6; ++h) {
    auto out = Reactor::push_batch({&ra, &rb, &rc}, torch::stack({a[3 + h], b[h], c[h]}));
    out_a.push_back(out[0]);
    out_b.push_back(out[1]);
    out_c.push_back(out[2]);
  }
  Reactor alone(engine, with(re_guid()));
  EXPECT_LT(motion_diff(torch::stack(out_a), streamed(alone, a)), 1e-4);
  alone.reset();
  EXPECT_LT(motion_diff(torch::stack(out_b), streamed(alone, b)), 1e-4);
  alone.reset();
  EXPECT_LT(motion_diff(torch::stack(out_c), streamed(alone, c)), 1e-4);
  GenerateOptions other;
  other.steps = 3;
  Reactor different(engine, with(other));
  EXPECT_THROW(Reactor::push_batch({&ra, &different}, torch::stack({a[0], b[0]})), UserError);
}

TEST(Stream, ResetStartsANewClipAtItsOwnOrigin) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto actor = moving_person(8, 9);
  Reactor r(engine, with(GenerateOptions{}));
  auto first = streamed(r, actor);
  r.reset();
  EXPECT_EQ(r.frames(), 0);
  auto shifted = actor.clone();
  shifted.select(1, kNumRows - 1).add_(torch::tensor({3.0f, 0.0f, -1.0f}));  // the same motion elsewhere
  auto second = streamed(r, shifted);
  second.select(1, kNumRows - 1).sub_(torch::tensor({3.0f, 0.0f, -1.0f}));
  EXPECT_LT(motion_diff(first, second), 1e-4);  // relative to its own first frame, as offline
}

TEST(Stream, ContextIsBoundedAndFramesPastMaxFramesWork) {
  auto engine = std::make_shared<StreamEngine>(tiny_run(1, 16));  // the model takes 16 positions
  auto actor = moving_person(40, 10);
  GenerateOptions g;
  Reactor r(engine, with(g, 8));
  std::vector<torch::Tensor> out;
  for (int64_t h = 0; h < 40; ++h) {
    out.push_back(r.push(actor[h]));
    EXPECT_LE(r.context_frames(), 8);
    EXPECT_GE(r.context_frames(), std::min<int64_t>(h + 1, 4));
  }
  auto s = torch::stack(out);
  EXPECT_TRUE(torch::isfinite(s).all().item<bool>());
  // Before the first slide the stream is the offline result; at the slide it starts to differ.
  auto reference = offline(engine->run(), actor.narrow(0, 0, 16), g);
  EXPECT_LT(motion_diff(s.narrow(0, 0, 8), reference.narrow(0, 0, 8)), 1e-4);
  EXPECT_GT(motion_diff(s.narrow(0, 8, 8), reference.narrow(0, 8, 8)), 1e-6);
  EXPECT_THROW(Reactor(engine, with(g, 17)), UserError);  // longer than max_frames
}

TEST(Stream, BetaIsSeededPerSession) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto actor = moving_person(6, 11);
  GenerateOptions g;
  g.guidance.beta = 0.2;
  Reactor a(engine, with(g, 0, 7)), b(engine, with(g, 0, 7)), c(engine, with(g, 0, 8));
  auto sa = streamed(a, actor), sb = streamed(b, actor), sc = streamed(c, actor);
  EXPECT_EQ(max_abs_diff(sa, sb), 0.0);
  EXPECT_GT(motion_diff(sa, sc), 1e-4);
  EXPECT_GT(motion_diff(sa, offline(engine->run(), actor, GenerateOptions{})), 1e-4);
  a.reset();  // reseeds
  EXPECT_EQ(max_abs_diff(streamed(a, actor), sa), 0.0);
  // Batched, each session still draws from its own generator.
  a.reset();
  c.reset();
  std::vector<torch::Tensor> batched_a;
  for (int h = 0; h < 6; ++h) batched_a.push_back(Reactor::push_batch({&c, &a}, torch::stack({actor[h], actor[h]}))[1]);
  EXPECT_LT(motion_diff(torch::stack(batched_a), sa), 1e-4);  // batched rows: gemm instead of gemv
}

TEST(Stream, RefusesWhatItCannotDoAndBadFramesLeaveTheSessionUnchanged) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  GenerateOptions traditional;
  traditional.guidance.kind = GuidanceKind::Traditional;
  EXPECT_THROW(Reactor(engine, with(traditional)), UserError);
  GenerateOptions foot = re_guid();
  foot.guidance.lambda_foot = 0.5;
  EXPECT_THROW(Reactor(engine, with(foot)), UserError);
  auto run = tiny_run();
  run.config.model.causal = false;
  EXPECT_THROW(StreamEngine{run}, UserError);

  auto actor = moving_person(5, 12);
  Reactor r(engine, with(GenerateOptions{}));
  std::vector<torch::Tensor> out;
  for (int64_t h = 0; h < 5; ++h) {
    if (h == 2) {
      EXPECT_THROW(r.push(torch::zeros({55, 3})), UserError);
      auto bad = actor[h].clone();
      bad[3][1] = std::nanf("");
      EXPECT_THROW(r.push(bad), UserError);
    }
    out.push_back(r.push(actor[h]));
  }
  EXPECT_LT(motion_diff(torch::stack(out), offline(engine->run(), actor, GenerateOptions{})), 1e-4);
}

TEST(StreamFrames, JsonNestedAndFlatAndRoundTrip) {
  auto frame = random_axis_angle(kNumRows, 2.0, torch::kFloat32);
  auto text = json_frame(frame);
  EXPECT_EQ(max_abs_diff(parse_json_frame(text), frame), 0.0);  // %.9g round-trips float32
  std::string flat = "[";
  for (int i = 0; i < 168; ++i) flat += (i ? "," : "") + std::to_string(i);
  flat += "]";
  auto f = parse_json_frame(flat);
  EXPECT_EQ(f.sizes(), (std::vector<int64_t>{56, 3}));
  EXPECT_EQ(f[1][2].item<float>(), 5.0f);
  for (const char* bad : {"", "{", "[1,2,3]", "{\"a\":1}", "[[1,2],[3,4]]", "[null]", "\"x\""}) {
    EXPECT_THROW(parse_json_frame(bad), UserError) << bad;
  }
  for (const char* first : {"\"0\"", "1e39", "null", "[0]"}) {
    std::string edited = flat;
    edited.replace(1, 1, first);  // the value 0 at the start of the flat frame
    EXPECT_THROW(parse_json_frame(edited), UserError) << first;
  }
  std::vector<float> raw(168, 0.5f);
  EXPECT_EQ(f32_frame(raw.data())[55][2].item<float>(), 0.5f);
  raw[100] = INFINITY;
  EXPECT_THROW(f32_frame(raw.data()), UserError);
}
