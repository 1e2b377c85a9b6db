// The streaming reaction engine (stream.h): exact against offline sampling, batched sessions,
// bounded context, seeded beta, refusals, the frame formats of `arflow stream`, and role switching
// (roles.h: the classifier's windows and debounce, generation that changes direction).
#include <gtest/gtest.h>

#include "arflow/errors.h"
#include "arflow/generate.h"
#include "arflow/model.h"
#include "arflow/pair_layout.h"
#include "arflow/skeleton.h"
#include "arflow/stream.h"
#include "role_annotation.h"
#include "role_classifier.h"
#include "role_eval.h"
#include "role_switching.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::expect_user_error;
using arflow::testing::max_abs_diff;
using arflow::testing::motion_diff;
using arflow::testing::moving_person;
using arflow::testing::random_axis_angle;
using arflow::testing::turn_scene;

namespace {

// A randomly initialised tiny online model with statistics of the scale of real features: 6D rows
// centred on the identity's [1,0,0,0,1,0] as real rotations are (centred on 0, the network's
// random 6D outputs sit near the decode's singularity, where a 1e-7 rounding difference between
// batched and one-frame passes becomes 1e-4 in a rotation entry).
ARFlowRun tiny_run(uint64_t seed = 1, int max_frames = 300, bool frame_owner_token = false) {
  torch::manual_seed(seed);
  ARFlowRun run;
  run.config = config_preset("tiny");
  run.config.model.max_frames = max_frames;
  run.config.model.frame_owner_token = frame_owner_token;
  run.net = std::make_shared<ARFlowNetImpl>(run.config.model);
  run.net->eval();
  auto mean = torch::zeros({kNumRows, 6});
  mean.narrow(0, 0, kNumJoints).select(1, 0).fill_(1);
  mean.narrow(0, 0, kNumJoints).select(1, 4).fill_(1);
  run.stats = {mean.reshape({kFeatureDim}), torch::full({kFeatureDim}, 0.5f)};
  return run;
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

// In reverse, with and without the frame-owner token (which both paths must pass as 1: the test
// sees the stream's reaction move when the token's row 1 is made row 0's).
TEST(Stream, EqualsOfflineInReverseForOtherStepCounts) {
  for (bool token : {false, true}) {
    auto engine = std::make_shared<StreamEngine>(tiny_run(4, 300, token));
    auto reactor = moving_person(10, 5);
    for (int steps : {1, 3}) {
      GenerateOptions g;
      g.reverse = true;
      g.steps = steps;
      Reactor r(engine, with(g));
      EXPECT_LT(motion_diff(streamed(r, reactor), offline(engine->run(), reactor, g)), 1e-4) << steps << token;
    }
    if (!token) continue;
    GenerateOptions g;
    g.reverse = true;
    Reactor r(engine, with(g));
    auto with_owner = streamed(r, reactor);
    {
      torch::NoGradGuard no_grad;
      auto& rows = engine->run().net->frame_owner_embedding->weight;
      rows[1].copy_(rows[0]);
    }
    r.reset();
    EXPECT_GT(motion_diff(streamed(r, reactor), with_owner), 1e-3);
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

// More rows than RE-GUID's gradient takes in loops (kMostFramesInLoops): the batch goes through
// autograd, which the stream's inference mode must not break, and equals each session alone (the
// loops). What push returns is a normal tensor a caller may change in place.
TEST(Stream, PushBatchOfMoreSessionsThanTheLoopsTakeEqualsEachAlone) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  const int64_t S = kMostFramesInLoops + 6;
  std::vector<torch::Tensor> actors = {moving_person(3, 21), moving_person(3, 22)};
  std::vector<std::unique_ptr<Reactor>> sessions;
  std::vector<Reactor*> batch;
  for (int64_t s = 0; s < S; ++s) {
    sessions.push_back(std::make_unique<Reactor>(engine, with(re_guid())));
    batch.push_back(sessions.back().get());
  }
  std::vector<torch::Tensor> out;
  for (int64_t h = 0; h < 3; ++h) {
    std::vector<torch::Tensor> frames;
    for (int64_t s = 0; s < S; ++s) frames.push_back(actors[s % 2][h]);
    out.push_back(Reactor::push_batch(batch, torch::stack(frames)));  // [S,56,3]
  }
  auto batched = torch::stack(out, 1);  // [S,3,56,3]
  for (int64_t a = 0; a < 2; ++a) {
    Reactor alone(engine, with(re_guid()));
    auto reference = streamed(alone, actors[a]);
    EXPECT_LT(motion_diff(batched[a], reference), 1e-4) << a;
    EXPECT_LT(motion_diff(batched[S - 2 + a], reference), 1e-4) << a;
    EXPECT_FALSE(reference.is_inference());
  }
  EXPECT_FALSE(out[0].is_inference());
  EXPECT_NO_THROW(out[0].add_(1));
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

// The clip frame turns with the scene: for any heading and shift of the given person, the partner
// is the same heading and shift of the partner, offline (RE-GUID and beta), streamed and in reverse.
TEST(Stream, ATurnedAndShiftedInputGivesTheTurnedAndShiftedPartner) {
  auto engine = std::make_shared<StreamEngine>(tiny_run(3));
  auto person = moving_person(12, 11);
  auto guided = re_guid();
  guided.guidance.beta = 0.01;
  GenerateOptions reverse;
  reverse.reverse = true;
  for (double angle : {0.9, -2.5}) {
    const auto shift = torch::tensor({-2.0, 0.0, 1.5});
    auto turned = turn_scene(person, angle, shift);
    for (const auto& g : {GenerateOptions{}, guided, reverse}) {
      torch::manual_seed(7);
      auto plain = offline(engine->run(), person, g);
      torch::manual_seed(7);
      auto moved = offline(engine->run(), turned, g);
      EXPECT_LT(motion_diff(turn_scene(plain, angle, shift), moved), 1e-4) << angle << " reverse " << g.reverse;
    }
    Reactor a(engine, with(guided, 0, 3)), b(engine, with(guided, 0, 3));
    EXPECT_LT(motion_diff(turn_scene(streamed(a, person), angle, shift), streamed(b, turned)), 1e-4) << angle;
  }
}

TEST(Stream, ContextIsBoundedAndFramesPastMaxFramesWork) {
  auto engine = std::make_shared<StreamEngine>(tiny_run(1, 16));  // the model takes 16 positions
  auto actor = moving_person(40, 10);
  GenerateOptions g;
  auto hard = with(g, 8);
  hard.fade = 0;  // the context changes in one frame (the crossfade: the next test)
  Reactor r(engine, hard);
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

TEST(Stream, ASlideCrossfadesIntoTheNextContext) {
  EXPECT_NEAR(crossfade_weight(1, 4), 0.15625, 1e-12);  // smoothstep(1/4) = 3/16 - 2/64
  EXPECT_NEAR(crossfade_weight(2, 4), 0.5, 1e-12);
  EXPECT_NEAR(crossfade_weight(4, 4), 1.0, 1e-12);
  auto engine = std::make_shared<StreamEngine>(tiny_run(1, 40));
  auto actor = moving_person(64, 13);
  GenerateOptions g;
  auto hard_options = with(g, 20), soft_options = with(g, 20);
  hard_options.fade = 0;
  soft_options.fade = 8;  // context 20: slides at 20, 30, 40, ...; the fade starts 8 frames before
  Reactor hard(engine, hard_options), soft(engine, soft_options);
  std::vector<torch::Tensor> out_hard, out_soft;
  for (int64_t h = 0; h < 64; ++h) {
    out_hard.push_back(hard.push(actor[h]));
    out_soft.push_back(soft.push(actor[h]));
    EXPECT_LE(soft.context_frames(), 20);
    EXPECT_EQ(soft.context_frames(), hard.context_frames()) << h;  // the same frames slide out
  }
  auto sh = torch::stack(out_hard), ss = torch::stack(out_soft);
  // Up to the first fade both are the offline result; the fade's first frame already differs.
  EXPECT_LT(motion_diff(ss.narrow(0, 0, 12), sh.narrow(0, 0, 12)), 1e-4);
  EXPECT_GT(motion_diff(ss.narrow(0, 12, 1), sh.narrow(0, 12, 1)), 1e-6);
  // (Whether the crossfade removes the jump needs a trained model: docs/streaming.md has the measurement.)
  // After the fade, the output is the next context's: it stays away from the hard slide's.
  EXPECT_GT(motion_diff(ss.narrow(0, 20, 10), sh.narrow(0, 20, 10)), 1e-6);
  EXPECT_EQ(soft.fade(), 8);
  EXPECT_EQ(Reactor(engine,
                    [&] {
                      auto o = soft_options;
                      o.fade = 50;
                      return o;
                    }())
                .fade(),
            9);  // context/2 - 1
  EXPECT_THROW(Reactor(engine,
                       [&] {
                         auto o = soft_options;
                         o.fade = -1;
                         return o;
                       }()),
               UserError);
}

TEST(Stream, FusedPassEqualsLibTorchOpsThroughSlidesAndFades) {
  // The fused one-token pass against the same schedule on LibTorch ops, through several slides of
  // an odd context (after each slide one held frame is pending for the next context) and an even
  // one, with a crossfade, RE-GUID and beta.
  const auto run = tiny_run(3, 40);
  EngineOptions ops;
  ops.fused = false;
  auto fused = std::make_shared<StreamEngine>(run), reference = std::make_shared<StreamEngine>(run, ops);
  auto actor = moving_person(45, 4);
  auto g = re_guid();
  g.guidance.beta = 0.05;
  for (int64_t context : {11, 12}) {
    auto o = with(g, context, 5);
    o.fade = 3;
    Reactor a(fused, o), b(reference, o);
    EXPECT_LT(motion_diff(streamed(a, actor), streamed(b, actor)), 1e-4) << context;
    EXPECT_EQ(a.context_frames(), b.context_frames());
  }
}

TEST(Stream, Int8WeightsStreamTheRoundedModelExactlyAndStayNearFp32) {
  const auto run = tiny_run(2);
  EngineOptions int8;
  int8.weights = WeightFormat::Int8;
  auto engine = std::make_shared<StreamEngine>(run, int8);
  auto actor = moving_person(20, 2);
  Reactor r(engine, with(re_guid()));
  auto s = streamed(r, actor);
  // The engine's run holds its rounded copy of G: offline sampling of it is the stream's result.
  EXPECT_LT(motion_diff(s, offline(engine->run(), actor, re_guid())), 1e-4);
  auto ff1 = [](ARFlowNetImpl& net) { return net.layers[0]->as<TransformerLayer>()->ff1->weight; };
  EXPECT_GT(max_abs_diff(ff1(engine->net()), ff1(*run.net)), 0);  // rounded in the engine's copy, not the caller's
  const double from_fp32 = motion_diff(s, offline(run, actor, re_guid()));
  EXPECT_GT(from_fp32, 1e-5);  // int8 is not fp32 ...
  EXPECT_LT(from_fp32, 0.05);  // ... but close (a rotation entry or a translation in m)
}

TEST(Stream, PushBatchOfSessionsFadingAtDifferentFramesEqualsEachAlone) {
  // Some sessions in a crossfade and some not, at other phases, with other contexts: the batch's
  // second pass runs on a subset of rows, and beta's noise of that pass is the first pass's; with
  // beta_correlation each session's noise continues its own last frame's.
  for (double correlation : {0.0, 0.8}) {
    SCOPED_TRACE(correlation);
    auto engine = std::make_shared<StreamEngine>(tiny_run(1, 40));
    GenerateOptions g = re_guid();
    g.guidance.beta = 0.2;
    g.guidance.beta_correlation = correlation;
    auto options = [&](int64_t context, int64_t fade, uint64_t seed) {
      auto o = with(g, context, seed);
      o.fade = fade;
      return o;
    };
    const std::vector<StreamOptions> kinds = {options(12, 3, 1), options(10, 0, 2), options(16, 5, 3)};
    std::vector<torch::Tensor> actors = {moving_person(35, 21), moving_person(30, 22), moving_person(30, 23)};
    std::vector<std::unique_ptr<Reactor>> batched;
    for (const auto& o : kinds) batched.push_back(std::make_unique<Reactor>(engine, o));
    std::vector<std::vector<torch::Tensor>> out(3);
    for (int64_t h = 0; h < 5; ++h) out[0].push_back(batched[0]->push(actors[0][h]));  // session 0 is 5 frames ahead
    for (int64_t h = 0; h < 30; ++h) {
      auto frames = torch::stack({actors[0][5 + h], actors[1][h], actors[2][h]});
      auto reactions = Reactor::push_batch({batched[0].get(), batched[1].get(), batched[2].get()}, frames);
      for (int k = 0; k < 3; ++k) out[k].push_back(reactions[k]);
    }
    for (int k = 0; k < 3; ++k) {
      Reactor alone(engine, kinds[k]);
      EXPECT_LT(motion_diff(torch::stack(out[k]), streamed(alone, actors[k])), 1e-4) << "session " << k;
    }
  }
}

TEST(Stream, CorrelatedBetaContinuesEachSessionsNoiseAndResetRestartsIt) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto actor = moving_person(8, 11);
  GenerateOptions white;
  white.guidance.beta = 0.2;
  GenerateOptions smooth = white;
  smooth.guidance.beta_correlation = 0.9;
  Reactor a(engine, with(white, 0, 7)), b(engine, with(smooth, 0, 7));
  auto sa = streamed(a, actor), sb = streamed(b, actor);
  // The first frame's draws start the process (e_0 = xi_0): the same reaction; later frames differ.
  EXPECT_LT(motion_diff(sa.narrow(0, 0, 1), sb.narrow(0, 0, 1)), 1e-6);
  EXPECT_GT(motion_diff(sa.narrow(0, 1, 7), sb.narrow(0, 1, 7)), 1e-4);
  b.reset();  // forgets the last frame's noise and reseeds
  EXPECT_EQ(max_abs_diff(streamed(b, actor), sb), 0.0);
  // Batched beside another session, each continues its own noise.
  Reactor other(engine, with(smooth, 0, 8));
  b.reset();
  std::vector<torch::Tensor> rows;
  for (int h = 0; h < 8; ++h) rows.push_back(Reactor::push_batch({&other, &b}, torch::stack({actor[h], actor[h]}))[1]);
  EXPECT_LT(motion_diff(torch::stack(rows), sb), 1e-4);
}

// --smoothing: the stream smooths each session's output frames as offline sampling does (one
// frame after another, from the first), beside another session in one batch too, and reset starts
// it again; the smoothed partner differs from the plain one and shakes less.
TEST(Stream, SmoothingEqualsOfflineFrameByFrameAndContinuesEachSession) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto actor = moving_person(16, 12);
  GenerateOptions smooth = re_guid();
  smooth.smoothing = 0.6;
  Reactor r(engine, with(smooth));
  auto s = streamed(r, actor);
  const auto offline_smooth = offline(engine->run(), actor, smooth);
  EXPECT_LT(motion_diff(s, offline_smooth), 1e-4);
  const auto plain = offline(engine->run(), actor, re_guid());
  EXPECT_GT(motion_diff(offline_smooth, plain), 1e-3);
  auto second = [](const torch::Tensor& m) {  // the root translation's acceleration, [T-2,3]
    auto t = m.select(1, kTranslationRow);
    return (t.narrow(0, 2, t.size(0) - 2) - 2 * t.narrow(0, 1, t.size(0) - 2) + t.narrow(0, 0, t.size(0) - 2));
  };
  EXPECT_LT(second(offline_smooth).norm().item<double>(), second(plain).norm().item<double>());
  r.reset();
  EXPECT_LT(motion_diff(streamed(r, actor), s), 1e-6);
  Reactor other(engine, with(re_guid()));
  r.reset();
  std::vector<torch::Tensor> rows;
  for (int h = 0; h < 16; ++h) rows.push_back(Reactor::push_batch({&other, &r}, torch::stack({actor[h], actor[h]}))[1]);
  EXPECT_LT(motion_diff(torch::stack(rows), s), 1e-4);
  GenerateOptions bad;
  bad.smoothing = 1;
  EXPECT_THROW(Reactor(engine, with(bad)), UserError);
}

// --foot-lock: each session holds its own feet as offline sampling does (lock_feet's state carried
// from frame to frame), alone and in a batch beside a session without it, and reset forgets them.
TEST(Stream, FootLockEqualsOfflineFrameByFrameAndContinuesEachSession) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto actor = moving_person(16, 12);
  GenerateOptions lock = re_guid();
  lock.smoothing = 0.5;
  lock.foot_lock = true;
  Reactor r(engine, with(lock));
  auto s = streamed(r, actor);
  const auto offline_lock = offline(engine->run(), actor, lock);
  EXPECT_LT(motion_diff(s, offline_lock), 1e-4);
  GenerateOptions unlocked = lock;
  unlocked.foot_lock = false;
  EXPECT_GT(motion_diff(offline_lock, offline(engine->run(), actor, unlocked)), 1e-3);  // it held a foot
  Reactor other(engine, with(unlocked));
  r.reset();
  std::vector<torch::Tensor> rows;
  for (int h = 0; h < 16; ++h) rows.push_back(Reactor::push_batch({&other, &r}, torch::stack({actor[h], actor[h]}))[1]);
  EXPECT_LT(motion_diff(torch::stack(rows), s), 1e-4);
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

// A bridge model (config bridge_noise) draws the bridge's noise per session, beside beta's: seeded,
// continued from frame to frame (reset restarts it), the same batched as alone; it varies the
// reaction where the same weights without the bridge give one.
TEST(Stream, TheBridgesNoiseIsSeededPerSessionBesideBetasAndBatchesAsAlone) {
  auto run = tiny_run();
  run.config.bridge_noise = 0.5;
  run.config.bridge_correlation = 0.9;
  auto engine = std::make_shared<StreamEngine>(run);
  auto plain = std::make_shared<StreamEngine>(tiny_run());  // the same weights, the straight path
  auto actor = moving_person(8, 11);
  GenerateOptions g;
  g.guidance.beta = 0.1;
  g.guidance.beta_correlation = 0.9;
  Reactor a(engine, with(g, 0, 7)), b(engine, with(g, 0, 7)), c(engine, with(g, 0, 8)), p(plain, with(g, 0, 7));
  auto sa = streamed(a, actor), sb = streamed(b, actor), sc = streamed(c, actor), sp = streamed(p, actor);
  EXPECT_TRUE(torch::isfinite(sa).all().item<bool>());
  EXPECT_EQ(max_abs_diff(sa, sb), 0.0);
  EXPECT_GT(motion_diff(sa, sc), 1e-4);
  EXPECT_GT(motion_diff(sa, sp), 1e-4);
  a.reset();
  EXPECT_EQ(max_abs_diff(streamed(a, actor), sa), 0.0);
  a.reset();
  c.reset();
  std::vector<torch::Tensor> batched;
  for (int h = 0; h < 8; ++h) batched.push_back(Reactor::push_batch({&c, &a}, torch::stack({actor[h], actor[h]}))[1]);
  EXPECT_LT(motion_diff(torch::stack(batched), sa), 1e-4);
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

// A session listed twice in one batch would run its frame twice against the same caches; a frame
// so far out that the reaction overflows would leave its non-finite tokens in the caches for every
// later frame (the server sent them as invalid JSON). Both are errors that change no session.
TEST(Stream, PushBatchRefusesARepeatAndKeepsNoNonFiniteReaction) {
  auto engine = std::make_shared<StreamEngine>(tiny_run());
  auto actor = moving_person(4, 21);
  Reactor r(engine, with(GenerateOptions{})), other(engine, with(GenerateOptions{}));
  r.push(actor[0]);
  EXPECT_NE(expect_user_error([&] {
              Reactor::push_batch({&r, &r}, torch::stack({actor[1], actor[1]}));
            }).find("again"),
            std::string::npos);
  EXPECT_EQ(r.frames(), 1);
  auto far = actor[1].clone();
  far[kTranslationRow].fill_(3e38f);  // finite float32, far past anything the model saw
  std::string what;
  try {
    auto reply = r.push(far);
    EXPECT_TRUE(torch::isfinite(reply).all().item<bool>()) << "a non-finite reaction was returned";
  } catch (const UserError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("not finite"), std::string::npos) << what;
  EXPECT_EQ(r.frames(), 1);
  // The session goes on as if the far frame had never come.
  std::vector<torch::Tensor> out = {other.push(actor[0])};
  for (int64_t h = 1; h < 4; ++h) {
    auto mine = r.push(actor[h]);
    out.push_back(other.push(actor[h]));
    EXPECT_LT(max_abs_diff(mine, out.back()), 1e-5) << "frame " << h;
  }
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

// ---------------------------------------------------------------- role switching (roles.h)

TEST(Roles, RequestsAreCheckedAgainstTheRun) {
  Config arflow;
  arflow.method = "arflow";
  EXPECT_NO_THROW(check_role_request("forward", false, false, arflow, false));
  EXPECT_NO_THROW(check_role_request("auto", true, false, arflow, false));
  EXPECT_THROW(check_role_request("sideways", false, false, arflow, false), UserError);
  EXPECT_THROW(check_role_request("auto", false, false, arflow, false), UserError);    // no classifier
  EXPECT_THROW(check_role_request("reverse", true, false, arflow, false), UserError);  // a classifier without auto
  EXPECT_THROW(check_role_request("forward", false, true, arflow, false), UserError);  // --reverse
  Config labelled = arflow;
  labelled.model.num_classes = 4;
  EXPECT_THROW(check_role_request("forward", false, false, labelled, false), UserError);
  Config baseline;
  baseline.method = "regennet";
  EXPECT_NO_THROW(check_role_request("forward", false, false, baseline, true));  // eval's forward-only row
  EXPECT_THROW(check_role_request("forward", false, false, baseline, false), UserError);
  EXPECT_THROW(check_role_request("auto", true, false, baseline, true), UserError);
}

TEST(Roles, GenerationFollowsEachDirectionAndCrossfadesAtTheSwitch) {
  auto engine = std::make_shared<StreamEngine>(tiny_run(6));
  const int64_t T = 24, s = 10, blend = 6;
  auto person = moving_person(T, 7);
  GenerateOptions g;
  StreamOptions o = with(g);
  auto reverse = torch::zeros({T}, torch::kLong);
  reverse.narrow(0, s, T - s).fill_(1);
  auto out = generate_with_roles(engine, person, reverse, o, blend, false);
  Reactor forward(engine, with(g, 0, 0));
  GenerateOptions gr;
  gr.reverse = true;
  Reactor backward(engine, with(gr, 0, 1));
  auto f = streamed(forward, person), b = streamed(backward, person);
  // before the switch the forward session's partner, from s + blend - 1 on the reverse one's, exactly
  EXPECT_LT(max_abs_diff(out.narrow(0, 0, s), f.narrow(0, 0, s)), 1e-6);
  EXPECT_LT(
      max_abs_diff(out.narrow(0, s + blend - 1, T - s - blend + 1), b.narrow(0, s + blend - 1, T - s - blend + 1)),
      1e-6);
  // in between, the translation moves from one to the other: at weight w it is (1-w) f + w b
  for (int64_t h = s; h < s + blend - 1; ++h) {
    const double u = double(h - s + 1) / blend, w = u * u * (3 - 2 * u);
    auto expected = (1 - w) * f[h][kTranslationRow] + w * b[h][kTranslationRow];
    EXPECT_LT(max_abs_diff(out[h][kTranslationRow], expected), 1e-5) << h;
  }
  // the two directions really differ (else the crossfade would be untested)
  EXPECT_GT(max_abs_diff(f.narrow(0, s, T - s), b.narrow(0, s, T - s)), 1e-2);
  // one direction only = that session alone
  EXPECT_LT(max_abs_diff(generate_with_roles(engine, person, torch::zeros({T}, torch::kLong), o, blend, false), f),
            1e-6);
  EXPECT_THROW(generate_with_roles(engine, person, torch::zeros({T - 1}, torch::kLong), o, blend, false), UserError);
  EXPECT_THROW(generate_with_roles(engine, person, torch::full({T}, 2, torch::kLong), o, blend, false), UserError);
}
