// End-to-end tests of the real `arflow` binary: help, version, bad input, fk and export.
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <random>

#include <nlohmann/json.hpp>

#include "arflow/npy.h"
#include "arflow/npz.h"
#include "arflow/pair_layout.h"
#include "arflow/rotation.h"
#include "arflow/skeleton.h"
#include "files.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::count_of;
using arflow::testing::max_abs_diff;
using arflow::testing::run;
using arflow::testing::TempDir;

namespace {

// A small plausible pair [T,56,6]: random moderate joint rotations, the reactor 1.2 m ahead.
torch::Tensor small_pair(int64_t T) {
  auto pair = torch::randn({T, kNumRows, 6}) * 0.2;
  pair.select(1, kTranslationRow).zero_();
  pair.select(1, kTranslationRow).select(1, 5).fill_(1.2);
  return pair;
}

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(Cli, HelpListsEverySubcommandAndVersionPrints) {
  auto help = run("--help");
  EXPECT_EQ(help.code, 0);
  for (const char* sub :
       {"synth", "train", "sample", "recognizer", "eval", "stream", "render", "export", "bench", "fk", "info"})
    EXPECT_NE(help.output.find(std::string("  ") + sub + " "), std::string::npos) << sub << "\n" << help.output;
  auto version = run("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.output.find("arflow 0."), std::string::npos) << version.output;
  for (const char* sub : {"info", "fk", "export", "train", "sample", "eval", "synth", "data", "render"}) {
    auto r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
  }
  EXPECT_NE(run("fk --help").output.find("--smplx"), std::string::npos);
}

TEST(Cli, NoSubcommandOrUnknownFlagIsBadUsage) {
  auto none = run("");
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(none.output.rfind("arflow: error: ", 0), 0u) << none.output;
  TempDir dir;
  write_npy(dir / "pair.npy", small_pair(4));
  auto unknown = run("info --motion " + (dir / "pair.npy") + " --bogus");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("arflow: error: "), std::string::npos);
  EXPECT_NE(unknown.output.find("--bogus"), std::string::npos) << unknown.output;
  EXPECT_EQ(count_lines(unknown.output), 1) << unknown.output;
  EXPECT_EQ(run("export --motion " + (dir / "pair.npy") + " --out x.npz --format fbx").code, 2);
}

TEST(Cli, BadMotionFilesExitTwoWithOneLineNamingTheFile) {
  TempDir dir;
  auto good = serialize_npy(small_pair(6));
  write_file_atomic(dir / "text.npy", "this is not an npy file\n");
  write_file_atomic(dir / "truncated.npy", good.substr(0, good.size() / 2));
  write_npy(dir / "int.npy", torch::zeros({6, 56, 6}, torch::kInt32));
  write_npy(dir / "shape.npy", torch::zeros({6, 55, 6}));
  auto nan = small_pair(6);
  nan[3][12][4] = NAN;
  write_npy(dir / "nan.npy", nan);
  auto inf = small_pair(6);
  inf[0][0][0] = INFINITY;
  write_npy(dir / "inf.npy", inf);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"missing.npy", "cannot open (No such file or directory)"},
      {"text.npy", "not a .npy file"},
      {"truncated.npy", "truncated"},
      {"int.npy", "motion must be float32"},
      {"shape.npy", "expected [T,56,6]"},
      {"nan.npy", "NaN or Inf (first at index [3,12,4])"},
      {"inf.npy", "NaN or Inf"},
  };
  for (const auto& [file, message] : cases) {
    for (const std::string sub : {"info", "fk", "export"}) {
      const std::string out = dir / (file + "." + sub + ".out");
      std::string args = sub + " --motion " + (dir / file) + (sub == "info" ? "" : " --out " + out);
      auto r = run(args);
      EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
      EXPECT_EQ(r.output, "arflow: error: " + (dir / file) + ": " + r.output.substr(r.output.find(": ", 16) + 2))
          << "message must start with the file name: " << r.output;
      EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
      EXPECT_EQ(count_lines(r.output), 1) << r.output;
      EXPECT_EQ(r.output.find("terminate"), std::string::npos);
      EXPECT_FALSE(std::filesystem::exists(out)) << "a failed run left " << out;
    }
  }
}

TEST(Cli, FkWritesTheJointsOurLibraryComputes) {
  TempDir dir;
  auto pair = small_pair(5);
  write_npy(dir / "pair.npy", pair);
  auto r = run("fk --motion " + (dir / "pair.npy") + " --out " + (dir / "joints.npy"));
  ASSERT_EQ(r.code, 0) << r.output;
  auto joints = read_npy(dir / "joints.npy");
  ASSERT_EQ(joints.sizes(), (std::vector<int64_t>{5, 2, 55, 3}));
  auto skeleton = Skeleton::default_adult();
  auto reactor = person_to_rotations(pair.narrow(-1, 3, 3));
  auto expected = forward_kinematics(skeleton, reactor.rotations, reactor.translation).joints;
  EXPECT_LT(max_abs_diff(joints.select(1, 1), expected), 1e-5);
  // The reactor stands 1.2 m ahead of the actor (z), pelvis at the rest height.
  EXPECT_NEAR(joints[0][1][0][2].item<float>() - joints[0][0][0][2].item<float>(), 1.2, 1e-5);
  // Samples [K,T,56,6] -> [K,T,2,55,3]
  write_npy(dir / "samples.npy", torch::stack({pair, pair}));
  ASSERT_EQ(run("fk --motion " + (dir / "samples.npy") + " --out " + (dir / "j2.npy")).code, 0);
  EXPECT_EQ(read_npy(dir / "j2.npy").sizes(), (std::vector<int64_t>{2, 5, 2, 55, 3}));
  auto info = run("info --json --motion " + (dir / "pair.npy"));
  EXPECT_EQ(info.code, 0) << info.output;
  EXPECT_NE(info.output.find("\"frames\": 5"), std::string::npos) << info.output;
}

TEST(Cli, ExportNpzHoldsSmplxParameterArrays) {
  TempDir dir;
  auto pair = small_pair(4);
  write_npy(dir / "pair.npy", pair);
  ASSERT_EQ(run("export --motion " + (dir / "pair.npy") + " --format npz --out " + (dir / "both.npz")).code, 0);
  NpzReader both(dir / "both.npz");
  EXPECT_EQ(both.names().size(), 16u);
  EXPECT_EQ(both.read("reactor_body_pose").sizes(), (std::vector<int64_t>{4, 63}));
  EXPECT_EQ(both.read("actor_left_hand_pose").sizes(), (std::vector<int64_t>{4, 45}));
  // body_pose = joints 1..21, transl = row 55
  EXPECT_LT(max_abs_diff(both.read("reactor_body_pose")[2].reshape({21, 3}), pair[2].narrow(0, 1, 21).narrow(1, 3, 3)),
            0.0 + 1e-7);
  EXPECT_LT(max_abs_diff(both.read("actor_transl"), pair.select(1, kTranslationRow).narrow(1, 0, 3)), 1e-7);
  ASSERT_EQ(run("export --motion " + (dir / "pair.npy") + " --person reactor --out " + (dir / "r.npz")).code, 0);
  NpzReader reactor(dir / "r.npz");
  EXPECT_TRUE(reactor.contains("body_pose"));
  EXPECT_FALSE(reactor.contains("actor_body_pose"));
  // bvh: one file per person, or the one asked for; --out must be a .bvh
  ASSERT_EQ(run("export --motion " + (dir / "pair.npy") + " --format bvh --out " + (dir / "a.bvh")).code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "a_actor.bvh") && std::filesystem::exists(dir / "a_reactor.bvh"));
  ASSERT_EQ(
      run("export --motion " + (dir / "pair.npy") + " --format bvh --person reactor --out " + (dir / "r.bvh")).code, 0);
  EXPECT_EQ(read_file_bytes(dir / "r.bvh"), read_file_bytes(dir / "a_reactor.bvh"));
  auto bvh = run("export --motion " + (dir / "pair.npy") + " --format bvh --out " + (dir / "a.txt"));
  EXPECT_EQ(bvh.code, 2);
  EXPECT_NE(bvh.output.find("give --out NAME.bvh"), std::string::npos) << bvh.output;
}

#include "arflow/config.h"
#include "arflow/dataset.h"
#include "arflow/generate.h"
#include "arflow/stream.h"
#include "baseline.h"

TEST(Cli, BenchPrintsEveryTableAndWritesItsNumbers) {
  TempDir dir;
  // A stand-in for the PyTorch peer that writes down the threads it was given: its BLAS must get
  // bench's one thread too (OpenBLAS's pool ignores torch.set_num_threads; docs/benchmarks.md).
  const std::string peer = dir / "peer.py";
  std::ofstream(peer) << "import json, os, sys\n"
                         "seen = {k: os.environ.get(k) for k in ('OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS')}\n"
                         "seen['argv'] = sys.argv[1:]\n"
                         "open(sys.argv[0] + '.seen', 'w').write(json.dumps(seen))\n"
                         "print(json.dumps({'torch': 'stand-in', 'params': 1}))\n";
  const bool has_torch = std::system("python3 -c 'import torch' > /dev/null 2>&1") == 0 ||
                         std::system("/usr/bin/python3 -c 'import torch' > /dev/null 2>&1") == 0;
  auto r = run("--threads 1 bench --config tiny --quick --peer " + peer + " --json " + (dir / "bench.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* line :
       {"ceilings: sgemm", "streaming, 1 session", "floor:", "16 sessions with push_batch",
        "offline sampling, batch 64 x 60", "generation by steps (Tab. 3)", "training step, batch 32 x 60"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  if (has_torch) {
    EXPECT_NE(r.output.find("peer (" + peer + ", torch stand-in"), std::string::npos) << r.output;
    auto seen = nlohmann::json::parse(read_file_bytes(peer + ".seen"));
    EXPECT_EQ(seen["OPENBLAS_NUM_THREADS"], "1");
    EXPECT_EQ(seen["OMP_NUM_THREADS"], "1");
    EXPECT_EQ(seen["argv"], nlohmann::json::parse(R"(["--threads", "1", "--quick"])"));
  } else {
    EXPECT_NE(r.output.find("peer: not run"), std::string::npos) << r.output;
  }
  auto j = nlohmann::json::parse(read_file_bytes(dir / "bench.json"));
  for (const char* key : {"sgemm_gflops", "copy_gbs", "train_step_s"}) EXPECT_GT(j[key].get<double>(), 0) << key;
  for (const char* engine : {"ops fp32", "fused fp32", "fused int8"}) {
    for (const char* sampling : {", none", ", re-guid + beta"}) {
      const auto& row = j["stream"][std::string(engine) + sampling];
      EXPECT_GT(row["p50_ms"].get<double>(), 0) << engine << sampling;
      EXPECT_GE(row["p99_ms"].get<double>(), row["p50_ms"].get<double>());
    }
    EXPECT_GT(j["stream"]["g_one_token_ms_per_step"][engine].get<double>(), 0) << engine;
    EXPECT_GT(j["push_batch16"][engine]["frames_per_s"].get<double>(), 0) << engine;
  }
  EXPECT_EQ(j["stream"]["none"], j["stream"]["fused fp32, none"]);
  EXPECT_GT(j["stream"]["naive"]["frame150_ms"].get<double>(), 0);
  EXPECT_GT(j["offline"]["5"]["s"].get<double>(), j["offline"]["2"]["s"].get<double>() * 0.5);
  EXPECT_EQ(j["parameters"].get<int64_t>(), 52160);  // the tiny preset, as train prints
  // Tab. 3: both methods at the preset, parameter counts as their trainings print them.
  const auto& by_steps = j["by_steps"];
  ASSERT_EQ(by_steps.size(), 2u) << by_steps.dump();
  EXPECT_EQ(by_steps["arflow tiny (x1, online)"]["parameters"].get<int64_t>(), 52160);
  EXPECT_EQ(by_steps["regennet tiny (diffusion, online)"]["parameters"].get<int64_t>(),
            RegenNet(config_preset("tiny").model)->parameter_count());
  for (const auto& [name, m] : by_steps.items())
    for (const char* steps : {"2", "5", "10"})
      EXPECT_GT(m["ms_per_frame"][steps].get<double>(), 0) << name << " " << steps;
}

TEST(Cli, StreamThroughAPipeEqualsSampleAndSkipsBadFrames) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 12 --test 4 --frames 30").code, 0);
  const std::string runp = dir / "run";
  ASSERT_EQ(run("train --data " + (dir / "d/synth_train.h5") + " --out " + runp + " --config tiny --steps 10").code, 0);
  ASSERT_EQ(run("data --data " + (dir / "d/synth_train.h5") + " --key N000001A002 --out " + (dir / "pair.npy")).code,
            0);
  auto pair = read_npy(dir / "pair.npy");  // [30,56,6]
  // Unguided and deterministic: the stream must be offline sampling exactly (RE-GUID's exactness is
  // tested in test_stream, where the push is sure to act; here it is checked more loosely below).
  const std::string flags = " --model " + runp + " --guidance none --beta 0";
  ASSERT_EQ(run("sample --actor " + (dir / "pair.npy") + " --out " + (dir / "offline.npy") + flags).code, 0);
  auto offline = read_npy(dir / "offline.npy").narrow(-1, 3, 3);  // the generated reactor [30,56,3]
  // jsonl: nested and flat frames, with bad lines among them (lines 3, 6, 10 and 14 of the input).
  {
    std::ofstream in(dir / "in.jsonl");
    std::string flat_bad = "[1e39";
    for (int i = 1; i < 168; ++i) flat_bad += ",0";
    flat_bad += "]";
    int frame = 0;
    for (int line = 1; frame < 30; ++line) {
      if (line == 3) {
        in << "not json\n";
        continue;
      }
      if (line == 6) {
        in << "[[0,0,0]]\n";
        continue;
      }
      if (line == 10) {
        in << flat_bad << "\n";
        continue;
      }
      if (line == 14) {
        in << "\n{\"frame\": 1}\n";
        continue;
      }  // a blank line is not a frame
      auto actor = pair[frame++].narrow(-1, 0, 3);
      if (line % 2) {
        in << json_frame(actor) << "\n";
      } else {
        auto flat = actor.contiguous();
        in << "[" << std::setprecision(9);
        for (int i = 0; i < 168; ++i) in << (i ? "," : "") << flat.data_ptr<float>()[i];
        in << "]\n";
      }
    }
  }
  auto s = arflow::testing::run_shell("(" + std::string(ARFLOW_BINARY) + " stream" + flags + " < " +
                                      (dir / "in.jsonl") + " > " + (dir / "out.jsonl") + ")");
  ASSERT_EQ(s.code, 0) << s.output;
  for (const char* line : {"arflow: error: frame 3: not JSON (skipped)", "arflow: error: frame 6: expected 56 rows",
                           "arflow: error: frame 10: a value is not a finite float32",
                           "arflow: error: frame 14: expected an array", "34 frames in, 30 reactions out, 4 skipped"})
    EXPECT_NE(s.output.find(line), std::string::npos) << line << "\n" << s.output;
  std::ifstream out(dir / "out.jsonl");
  std::vector<torch::Tensor> frames;
  for (std::string line; std::getline(out, line);) frames.push_back(parse_json_frame(line));
  ASSERT_EQ(frames.size(), 30u);
  EXPECT_LT(arflow::testing::motion_diff(torch::stack(frames), offline), 1e-4);
  // f32: 30 raw frames and 10 stray bytes at the end.
  {
    std::ofstream in(dir / "in.f32", std::ios::binary);
    auto actor = pair.narrow(-1, 0, 3).contiguous();
    in.write(reinterpret_cast<const char*>(actor.data_ptr<float>()), actor.numel() * 4);
    in.write("0123456789", 10);
  }
  auto b = arflow::testing::run_shell("(" + std::string(ARFLOW_BINARY) + " stream --format f32" + flags + " < " +
                                      (dir / "in.f32") + " > " + (dir / "out.f32") + ")");
  ASSERT_EQ(b.code, 0) << b.output;
  EXPECT_NE(b.output.find("frame 31: incomplete: 10 of 672 bytes"), std::string::npos) << b.output;
  auto bytes = read_file_bytes(dir / "out.f32");
  ASSERT_EQ(bytes.size(), 30u * 672);
  auto raw = torch::from_blob(bytes.data(), {30, 56, 3}, torch::kFloat32);
  EXPECT_LT(arflow::testing::motion_diff(raw, offline), 1e-4);
  // Int8 weights: the stream is offline sampling of the same rounded model.
  ASSERT_EQ(run("sample --weights int8 --actor " + (dir / "pair.npy") + " --out " + (dir / "int8.npy") + flags).code,
            0);
  auto q = arflow::testing::run_shell("(" + std::string(ARFLOW_BINARY) + " stream --weights int8 --format f32" + flags +
                                      " < " + (dir / "in.f32") + " > " + (dir / "int8.f32") + ")");
  ASSERT_EQ(q.code, 0) << q.output;
  auto int8_bytes = read_file_bytes(dir / "int8.f32");
  ASSERT_EQ(int8_bytes.size(), 30u * 672);
  auto int8_offline = read_npy(dir / "int8.npy").narrow(-1, 3, 3);
  // The stream's products also round the activations to int16 (offline sampling keeps them fp32):
  // measured 1.0e-3 here, a hundredth of what rounding the weights moves (0.096).
  const double activations_moved =
      arflow::testing::motion_diff(torch::from_blob(int8_bytes.data(), {30, 56, 3}, torch::kFloat32), int8_offline);
  const double weights_moved = arflow::testing::motion_diff(int8_offline, offline);
  EXPECT_LT(activations_moved, 5e-3);
  EXPECT_GT(weights_moved, 1e-6);  // int8 really rounded the weights
  EXPECT_LT(activations_moved, weights_moved / 10) << weights_moved;
  EXPECT_EQ(run("stream --weights int4" + flags).code, 2);
  // The defaults (RE-GUID, beta 0 for determinism): the penetration loss is piecewise (a hinge, the
  // nearest capsule), and its gradient is divided by the feature std, so the 1e-6 difference of
  // G's matrix-vector and matrix-matrix paths can grow; measured 1.4e-4 here (docs/streaming.md).
  const std::string guided = " --model " + runp + " --beta 0";
  ASSERT_EQ(run("sample --actor " + (dir / "pair.npy") + " --out " + (dir / "guided.npy") + guided).code, 0);
  auto g = arflow::testing::run_shell("(" + std::string(ARFLOW_BINARY) + " stream --format f32" + guided + " < " +
                                      (dir / "in.f32") + " > " + (dir / "guided.f32") + ")");
  ASSERT_EQ(g.code, 0) << g.output;
  auto guided_bytes = read_file_bytes(dir / "guided.f32");
  ASSERT_EQ(guided_bytes.size(), 30u * 672);
  EXPECT_LT(arflow::testing::motion_diff(torch::from_blob(guided_bytes.data(), {30, 56, 3}, torch::kFloat32),
                                         read_npy(dir / "guided.npy").narrow(-1, 3, 3)),
            1e-3);
  // Bad flags and what streaming cannot do: exit 2 with one line.
  EXPECT_EQ(run("stream --format csv" + flags).code, 2);
  auto trad = run("stream --guidance traditional" + guided);
  EXPECT_EQ(trad.code, 2);
  EXPECT_NE(trad.output.find("arflow: error: --guidance: traditional guidance"), std::string::npos) << trad.output;
  EXPECT_EQ(run("stream --lambda-foot 0.5" + guided).code, 2);
  EXPECT_EQ(run("stream --context 100000" + flags).code, 2);
  // A context longer than the training clips works, with one warning.
  auto longer = arflow::testing::run_shell("(" + std::string(ARFLOW_BINARY) + " stream --context 80" + flags + " < " +
                                           (dir / "in.jsonl") + " > /dev/null)");
  EXPECT_EQ(longer.code, 0) << longer.output;
  EXPECT_NE(longer.output.find("warning: --context 80 is longer than the clips the model was trained on (60 frames)"),
            std::string::npos)
      << longer.output;
}

namespace {
// The generated frames of an `arflow stream` output file, either format -> [N,56,3].
torch::Tensor stream_output(const std::string& path, bool f32) {
  if (f32) {
    auto bytes = read_file_bytes(path);
    const int64_t n = static_cast<int64_t>(bytes.size() / (kNumRows * 3 * 4));
    return torch::from_blob(bytes.data(), {n, kNumRows, 3}, torch::kFloat32).clone();
  }
  std::ifstream in(path);
  std::vector<torch::Tensor> frames;
  for (std::string line; std::getline(in, line);) frames.push_back(parse_json_frame(line));
  return frames.empty() ? torch::zeros({0, kNumRows, 3}) : torch::stack(frames);
}
// Writes the actor frames [N,56,3] as a stream's input, with garbage among them: about one frame
// in 50 is preceded by a bad one of several kinds (seeded by `seed`), then the real frame follows.
// Returns how many bad frames were written.
int write_stream_input(const std::string& path, const torch::Tensor& actor, bool f32, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::ofstream out(path, std::ios::binary);
  const auto frames = actor.contiguous();
  const float* values = frames.data_ptr<float>();
  const size_t per_frame = kNumRows * 3;
  int bad = 0;
  for (int64_t i = 0; i < frames.size(0); ++i) {
    if (rng() % 50 == 0) {
      ++bad;
      if (f32) {  // 168 random words with a NaN or an Inf among them
        std::vector<float> junk(per_frame);
        for (auto& v : junk) v = static_cast<float>(static_cast<int64_t>(rng() % 2000) - 1000) / 7.0f;
        junk[rng() % per_frame] = rng() % 2 ? std::nanf("") : INFINITY;
        out.write(reinterpret_cast<const char*>(junk.data()), static_cast<std::streamsize>(junk.size() * 4));
      } else {
        std::string line;
        switch (rng() % 6) {
          case 0:
            line = "not json";
            break;
          case 1:
            line = "[[0,0,0]]";
            break;  // too few rows
          case 2:
            line = "[" + std::string(20000, '9') + "]";
            break;  // one huge number, a long line
          case 3:
            line = "{\"frame\": 1}";
            break;
          case 4:  // 168 numbers, one beyond float32
            line = "[1e39";
            for (int k = 1; k < 168; ++k) line += ",0";
            line += "]";
            break;
          default:  // binary bytes, no newline among them
            for (int k = 0; k < 300; ++k) {
              const char c = static_cast<char>(1 + rng() % 255);
              line += c == '\n' ? 'x' : c;
            }
        }
        out << line << "\n";
      }
    }
    if (f32)
      out.write(reinterpret_cast<const char*>(values + i * per_frame), static_cast<std::streamsize>(per_frame * 4));
    else
      out << json_frame(frames[i]) << "\n";
  }
  return bad;
}
}  // namespace

TEST(Cli, SixteenConcurrentStreamsWithGarbageFramesStayOnTheirCleanResult) {
  // 16 `arflow stream` processes at once, 1,000 frames each (32 context slides; ARFLOW_STRESS_FRAMES
  // sets another count: the 10,000 of docs/reliability.md take ~12 min here), half jsonl and
  // half f32, each with its own garbage frames mixed in. Every one must skip exactly its bad
  // frames, go on, and produce the same reactions as one clean stream of the valid frames (same
  // thread count, so bit for bit). Up to the first slide's crossfade the clean stream is offline
  // sampling (the unguided, deterministic case; after it, it is not by design: docs/streaming.md).
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 12 --test 2 --frames 30").code, 0);
  const std::string runp = dir / "run";
  ASSERT_EQ(run("train --data " + (dir / "d/synth_train.h5") + " --out " + runp + " --config tiny --steps 10").code, 0);
  std::vector<torch::Tensor> clips;
  for (const auto& s : read_dataset(dir / "d/synth_train.h5").sequences) clips.push_back(s.motion.narrow(-1, 0, 3));
  const int64_t frames = std::getenv("ARFLOW_STRESS_FRAMES") ? std::atoll(std::getenv("ARFLOW_STRESS_FRAMES")) : 1000;
  ASSERT_GE(frames, 60) << "ARFLOW_STRESS_FRAMES";
  auto actor =
      torch::cat(clips).repeat({frames / (12 * 30) + 1, 1, 1}).narrow(0, 0, frames).contiguous();  // [frames,56,3]
  const std::string stream =
      std::string(ARFLOW_BINARY) + " --threads 1 stream --model " + runp + " --guidance none --beta 0";
  {
    std::ofstream clean(dir / "clean.f32", std::ios::binary);
    clean.write(reinterpret_cast<const char*>(actor.data_ptr<float>()),
                static_cast<std::streamsize>(actor.numel() * 4));
  }
  // (In parentheses: run_shell appends its own "< /dev/null".)
  auto reference = arflow::testing::run_shell("(" + stream + " --format f32 < " + (dir / "clean.f32") + " > " +
                                              (dir / "clean.out") + ")");
  ASSERT_EQ(reference.code, 0) << reference.output;
  const auto clean = stream_output(dir / "clean.out", true);
  ASSERT_EQ(clean.size(0), frames);
  // Offline on the first 50 frames (the default context 60 and fade 10: the first crossfade starts at 50).
  auto pair = torch::zeros({60, kNumRows, 6});
  pair.narrow(-1, 0, 3).copy_(actor.narrow(0, 0, 60));
  write_npy(dir / "first.npy", pair);
  ASSERT_EQ(run("--threads 1 sample --model " + runp + " --guidance none --beta 0 --actor " + (dir / "first.npy") +
                " --out " + (dir / "first_out.npy"))
                .code,
            0);
  EXPECT_LT(arflow::testing::motion_diff(clean.narrow(0, 0, 50),
                                         read_npy(dir / "first_out.npy").narrow(-1, 3, 3).narrow(0, 0, 50)),
            1e-4);
  // The 16 streams, all at once.
  std::vector<int> bad(16);
  std::string all;
  for (int k = 0; k < 16; ++k) {
    const bool f32 = k % 2;
    const std::string in = dir / ("in" + std::to_string(k)), out = dir / ("out" + std::to_string(k));
    bad[k] = write_stream_input(in, actor, f32, 100 + k);
    all += "(" + stream + (f32 ? " --format f32" : "") + " < " + in + " > " + out + " 2> " + out + ".err; echo $? > " +
           out + ".code) & ";
  }
  auto ran = arflow::testing::run_shell("(" + all + "wait)");
  ASSERT_EQ(ran.code, 0) << ran.output;
  for (int k = 0; k < 16; ++k) {
    const std::string out = dir / ("out" + std::to_string(k));
    const std::string err = read_file_bytes(out + ".err");
    EXPECT_EQ(std::atoi(read_file_bytes(out + ".code").c_str()), 0) << "stream " << k << ": " << err.substr(0, 2000);
    EXPECT_GT(bad[k], frames / 100) << "stream " << k;
    EXPECT_EQ(count_of(err, "arflow: error: frame "), bad[k]) << "stream " << k;
    EXPECT_NE(err.find(std::to_string(frames + bad[k]) + " frames in, " + std::to_string(frames) + " reactions out, " +
                       std::to_string(bad[k]) + " skipped"),
              std::string::npos)
        << "stream " << k << ": " << err.substr(err.size() > 400 ? err.size() - 400 : 0);
    const auto got = stream_output(out, k % 2);
    ASSERT_EQ(got.size(0), frames) << "stream " << k;
    EXPECT_EQ(max_abs_diff(got, clean), 0) << "stream " << k << " drifted from the clean stream";
  }
}

TEST(Cli, SynthWritesBothSplitsDeterministicallyAndDataReadsThem) {
  TempDir dir;
  auto r = run("synth --out " + (dir / "a") + " --train 20 --test 10 --seed 5");
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(run("synth --out " + (dir / "b") + " --train 20 --test 10 --seed 5").code, 0);
  auto a = read_dataset(dir / "a/synth_train.h5"), b = read_dataset(dir / "b/synth_train.h5");
  ASSERT_EQ(a.sequences.size(), 20u);
  EXPECT_EQ(read_dataset(dir / "a/synth_test.h5").sequences.size(), 10u);
  EXPECT_EQ(a.sequences[7].key, "N000007A008");
  for (size_t i = 0; i < a.sequences.size(); ++i)
    EXPECT_TRUE(torch::equal(a.sequences[i].motion, b.sequences[i].motion));
  auto info = run("data --data " + (dir / "a/synth_train.h5"));
  EXPECT_EQ(info.code, 0) << info.output;
  EXPECT_NE(info.output.find("synth flavour, 20 sequences, 10 classes"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("high_five"), std::string::npos);
  auto key = run("data --data " + (dir / "a/synth_train.h5") + " --key N000003A004 --out " + (dir / "hug.npy"));
  ASSERT_EQ(key.code, 0) << key.output;
  EXPECT_TRUE(torch::equal(read_npy(dir / "hug.npy"), a.sequences[3].motion));
  auto sheet = run("render --motion " + (dir / "hug.npy") + " --out " + (dir / "hug.png") + " --panels 3");
  ASSERT_EQ(sheet.code, 0) << sheet.output;
  EXPECT_EQ(read_file_bytes(dir / "hug.png").substr(1, 3), "PNG");
  EXPECT_EQ(run("render --motion " + (dir / "hug.npy") + " --out " + (dir / "hug.txt")).code, 2);
  EXPECT_EQ(run("synth --out " + (dir / "c") + " --train 0").code, 2);
}

TEST(Cli, BadDatasetFilesExitTwoNamingFileAndKey) {
  TempDir dir;
  write_file_atomic(dir / "text.h5", "plain text");
  write_dataset(dir / "nan.h5", {"a"}, {{"N000000A001", torch::zeros({4, 56, 6}), 0, {}}});
  write_dataset(dir / "a027.h5", {}, {{"S001C001P001R001A027", torch::zeros({4, 56, 6}), 0, {}}});
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"data --data " + (dir / "missing.h5"), (dir / "missing.h5") + ": cannot open"},
           {"data --data " + (dir / "text.h5"), (dir / "text.h5") + ": not an HDF5 file"},
           {"data --data " + (dir / "a027.h5") + " --flavour ntu",
            (dir / "a027.h5") + "[S001C001P001R001A027]: NTU action A027 is not a two-person class"},
           {"data --data " + (dir / "nan.h5") + " --flavour nonsense", "--flavour"},
           {"data --data " + (dir / "nan.h5") + " --key N000009A001 --out " + (dir / "x.npy"),
            (dir / "nan.h5") + ": no sequence with key 'N000009A001'"}}) {
    auto r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("arflow: error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << r.output;
  }
}

TEST(Cli, TrainResumeSampleEndToEnd) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 12 --test 4 --frames 30").code, 0);
  const std::string data = dir / "d/synth_train.h5", runp = dir / "run";
  auto t = run("train --data " + data + " --out " + runp + " --config tiny --steps 20 --save-every 10");
  ASSERT_EQ(t.code, 0) << t.output;
  EXPECT_NE(t.output.find("52160 parameters"), std::string::npos) << t.output;
  for (const char* f : {"config.json", "model.pt", "log.jsonl", "loss.html"})
    EXPECT_TRUE(std::filesystem::exists(runp + "/" + f)) << f;
  // Resume to 30 steps; starting over without --resume is refused.
  auto again = run("train --data " + data + " --out " + runp + " --config tiny --steps 30 --resume");
  EXPECT_EQ(again.code, 0) << again.output;
  auto done = run("train --data " + data + " --out " + runp + " --config tiny --steps 30 --resume");
  EXPECT_EQ(done.code, 0) << done.output;
  EXPECT_NE(done.output.find("already at step 30 of 30: nothing to do"), std::string::npos) << done.output;
  EXPECT_EQ(done.output.find("loss 0.0000"), std::string::npos) << done.output;
  auto over = run("train --data " + data + " --out " + runp + " --config tiny --steps 30");
  EXPECT_EQ(over.code, 2);
  EXPECT_NE(over.output.find("already exists"), std::string::npos) << over.output;
  auto mismatch = run("train --data " + data + " --out " + runp + " --config small --steps 40 --resume");
  EXPECT_EQ(mismatch.code, 2) << mismatch.output;
  EXPECT_NE(mismatch.output.find("different model config"), std::string::npos) << mismatch.output;
  // Sample: one pair, K samples, an .h5 + key input, reverse.
  ASSERT_EQ(run("data --data " + data + " --key N000001A002 --out " + (dir / "pair.npy")).code, 0);
  auto s = run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --out " + (dir / "out.npy"));
  ASSERT_EQ(s.code, 0) << s.output;
  auto out = read_npy(dir / "out.npy");
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{30, 56, 6}));
  EXPECT_TRUE(torch::isfinite(out).all().item<bool>());
  EXPECT_TRUE(torch::equal(out.narrow(-1, 0, 3), read_npy(dir / "pair.npy").narrow(-1, 0, 3)));  // actor kept
  ASSERT_EQ(run("sample --model " + runp + " --actor " + data + " --key N000002A003 --count 3 --steps 2 --out " +
                (dir / "k.npy"))
                .code,
            0);
  EXPECT_EQ(read_npy(dir / "k.npy").sizes(), (std::vector<int64_t>{3, 30, 56, 6}));
  ASSERT_EQ(
      run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --reverse --out " + (dir / "rev.npy")).code,
      0);
  auto rev = read_npy(dir / "rev.npy");
  EXPECT_TRUE(torch::equal(rev.narrow(-1, 3, 3), read_npy(dir / "pair.npy").narrow(-1, 3, 3)));  // reactor kept
  EXPECT_TRUE(torch::isfinite(rev).all().item<bool>());
  // Reverse never reads the actor: the same from the reactor alone, and from a pair whose actor is
  // somewhere else entirely.
  auto pair = read_npy(dir / "pair.npy");
  write_npy(dir / "reactor.npy", pair.narrow(-1, 3, 3).contiguous());
  auto moved = pair.clone();
  moved.narrow(-1, 0, 3).copy_(torch::randn({30, 56, 3}));
  write_npy(dir / "moved.npy", moved);
  for (const char* input : {"reactor.npy", "moved.npy"}) {
    auto r = run("sample --model " + runp + " --actor " + (dir / input) + " --reverse --out " + (dir / "rev2.npy"));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(torch::equal(read_npy(dir / "rev2.npy"), rev)) << input;
  }
  // A clip longer than the training clips: one warning.
  write_npy(dir / "long.npy", torch::cat({pair, pair, pair}).contiguous());
  auto longer = run("sample --model " + runp + " --actor " + (dir / "long.npy") + " --out " + (dir / "l.npy"));
  ASSERT_EQ(longer.code, 0) << longer.output;
  EXPECT_NE(longer.output.find("warning: the motion has 90 frames; the model was trained on clips of 60"),
            std::string::npos)
      << longer.output;
  auto ev =
      run("eval --model " + runp + " --data " + (dir / "d/synth_test.h5") + " --train-data " + data + " --samples 4");
  EXPECT_EQ(ev.code, 0) << ev.output;
  EXPECT_NE(ev.output.find("baseline: mean partner"), std::string::npos) << ev.output;
  // --x0-from head reaches the sampler in eval too.
  for (const char* source : {"eq11", "head"})
    ASSERT_EQ(run("eval --model " + runp + " --data " + (dir / "d/synth_test.h5") + " --train-data " + data +
                  " --samples 4 --x0-from " + source + " --json " + (dir / (std::string(source) + ".json")))
                  .code,
              0);
  auto model_row = [&](const char* source) {
    return nlohmann::json::parse(read_file_bytes(dir / (std::string(source) + ".json")))["rows"][1]["mpjpe_m"]
        .get<double>();
  };
  EXPECT_NE(model_row("eq11"), model_row("head"));
  // --per-actor K: the spread of K reactions to each actor is about zero when sampling is
  // deterministic (beta 0) and grows with beta (Eq. 16-17); 1, or with --recognizer, is refused.
  auto spread = [&](const std::string& beta) {
    auto e = run("eval --model " + runp + " --data " + (dir / "d/synth_test.h5") + " --train-data " + data +
                 " --samples 3 --per-actor 3 --beta " + beta + " --json " + (dir / "spread.json"));
    EXPECT_EQ(e.code, 0) << e.output;
    EXPECT_NE(e.output.find("per-actor diversity (3 reactions"), std::string::npos) << e.output;
    auto j = nlohmann::json::parse(read_file_bytes(dir / "spread.json"));
    EXPECT_EQ(j["per_actor"], 3);
    return j["per_actor_diversity"].get<double>();
  };
  const double fixed = spread("0"), random = spread("0.3");
  EXPECT_LT(fixed, 1e-3);
  EXPECT_GT(random, 100 * std::max(fixed, 1e-4));
  for (const std::string& bad : std::vector<std::string>{" --per-actor 1", " --per-actor 3 --recognizer " + runp}) {
    auto e = run("eval --model " + runp + " --data " + (dir / "d/synth_test.h5") + " --train-data " + data + bad);
    EXPECT_EQ(e.code, 2) << bad << "\n" << e.output;
    EXPECT_NE(e.output.find("--per-actor"), std::string::npos) << e.output;
  }
  auto evr = run("eval --model " + runp + " --data " + (dir / "d/synth_test.h5") + " --train-data " + data +
                 " --samples 4 --reverse --json " + (dir / "rev.json"));
  EXPECT_EQ(evr.code, 0) << evr.output;
  auto j = nlohmann::json::parse(read_file_bytes(dir / "rev.json"));
  EXPECT_EQ(j["direction"], "reverse");
  EXPECT_EQ(j["rows"].size(), 4u);
  for (const char* column : {"if_percent", "iv_cm3", "skate_cm", "diversity", "contact_share"})
    EXPECT_TRUE(j["rows"][1].contains(column)) << column;
  // Half-samples of the test persons: the real row's MPJPE (0 for every person) has a point as
  // its bounds; a model's bounds hold its MPJPE (a mean, so the bias shift is about 0).
  EXPECT_EQ(j["rows"][0]["persons95"]["mpjpe_m"], nlohmann::json::array({0.0, 0.0}));
  const auto model_bounds = j["rows"][1]["persons95"]["mpjpe_m"];
  ASSERT_TRUE(model_bounds.is_array()) << j["rows"][1].dump();
  EXPECT_LT(model_bounds[0].get<double>(), model_bounds[1].get<double>());
  EXPECT_LE(model_bounds[0].get<double>(), j["rows"][1]["mpjpe_m"].get<double>() + 1e-9);
  EXPECT_GE(model_bounds[1].get<double>(), j["rows"][1]["mpjpe_m"].get<double>() - 1e-9);
  EXPECT_TRUE(j["rows"][1]["persons95"]["frechet"].is_array());
  EXPECT_NE(evr.output.find("intervals over halves of the test persons"), std::string::npos) << evr.output;
  EXPECT_NE(j["guidance"].get<std::string>().find("re-guid lambda_pene=2"), std::string::npos);
  EXPECT_NE(evr.output.find("IF %"), std::string::npos) << evr.output;
  // Guidance through the binary: RE-GUID (the default) with beta 0.05 gives K different reactions
  // and is seeded; --beta 0 --guidance none gives K equal ones; traditional guidance runs.
  ASSERT_EQ(run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --count 3 --beta 0.05 --out " +
                (dir / "g1.npy"))
                .code,
            0);
  ASSERT_EQ(run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --count 3 --beta 0.05 --out " +
                (dir / "g2.npy"))
                .code,
            0);
  auto g1 = read_npy(dir / "g1.npy");
  EXPECT_TRUE(torch::equal(g1, read_npy(dir / "g2.npy")));
  EXPECT_GT(max_abs_diff(g1[0], g1[1]), 1e-2);
  ASSERT_EQ(run("sample --model " + runp + " --actor " + (dir / "pair.npy") +
                " --count 2 --guidance none --beta 0 --out " + (dir / "g3.npy"))
                .code,
            0);
  auto g3 = read_npy(dir / "g3.npy");
  EXPECT_LT(max_abs_diff(g3[0], g3[1]), 1e-4);  // alike up to the batch's float rounding
  ASSERT_EQ(run("sample --model " + runp + " --actor " + (dir / "pair.npy") +
                " --guidance traditional --lambda-foot 0.5 --out " + (dir / "g4.npy"))
                .code,
            0);
  EXPECT_TRUE(torch::isfinite(read_npy(dir / "g4.npy")).all().item<bool>());
  // Guidance values out of range: a clear error, exit 2, nothing written.
  for (const char* bad_flag : {"--lambda-pene -1", "--w 1.5", "--w -0.1", "--beta 2", "--beta -0.5", "--zeta -1",
                               "--lambda-foot -0.5", "--w nan", "--beta-correlation 1.5", "--beta-correlation -0.1"}) {
    auto r =
        run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " " + bad_flag + " --out " + (dir / "x.npy"));
    EXPECT_EQ(r.code, 2) << bad_flag;
    const std::string flag = std::string(bad_flag).substr(0, std::string(bad_flag).find(' '));
    EXPECT_NE(r.output.find("arflow: error: " + flag), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.npy")) << bad_flag;
  }
  // Bad inputs.
  std::filesystem::create_directories(dir / "bad");
  write_file_atomic(dir / "bad/config.json", read_file_bytes(runp + "/config.json"));
  write_file_atomic(dir / "bad/model.pt", "this is not a checkpoint");
  auto bad = run("sample --model " + (dir / "bad") + " --actor " + (dir / "pair.npy") + " --out " + (dir / "b.npy"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("model.pt: not an arflow checkpoint"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "b.npy"));
  EXPECT_EQ(
      run("sample --model " + (dir / "nothing") + " --actor " + (dir / "pair.npy") + " --out " + (dir / "c.npy")).code,
      2);
  // A hand-edited config.json asking for absurd sizes is refused before anything is allocated
  // (10^6 layers once made sample allocate until the kernel killed it), and heads 0 is no crash.
  auto config = nlohmann::json::parse(read_file_bytes(runp + "/config.json"));
  std::filesystem::create_directories(dir / "huge");
  write_file_atomic(dir / "huge/model.pt", read_file_bytes(runp + "/model.pt"));
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"/model/layers:1000000", "model.layers must be in [1, 256], got 1000000"},
      {"/model/d_model:16384", "the model would have"},
      {"/model/heads:0", "model.heads must be in [1, "},
      {"/model/ff:-5", "model.ff must be in"},
      {"/train/clip_frames:100000000", "train.clip_frames must be in"}};
  for (const auto& [edit, message] : edits) {
    auto edited = config;
    const auto colon = edit.find(':');
    edited[nlohmann::json::json_pointer(edit.substr(0, colon))] = std::stoll(edit.substr(colon + 1));
    if (edit.rfind("/model/d_model", 0) == 0) edited["model"]["layers"] = 256;
    write_file_atomic(dir / "huge/config.json", edited.dump());
    const auto t0 = std::chrono::steady_clock::now();
    auto r = run("sample --model " + (dir / "huge") + " --actor " + (dir / "pair.npy") + " --out " + (dir / "h.npy"));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.code, 2) << edit << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << edit << "\n" << r.output;
    EXPECT_LT(seconds, 10) << edit;
  }
}

TEST(Cli, TrainSkipsCorruptSequencesOnlyWhenAsked) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 6 --test 2 --frames 20").code, 0);
  auto good = read_dataset(dir / "d/synth_train.h5");
  auto sequences = good.sequences;
  sequences.push_back({"N000099A042", sequences[0].motion, 0, {}});  // class 42 of 10: no label
  write_dataset(dir / "bad.h5", good.classes, sequences);
  auto refused = run("train --data " + (dir / "bad.h5") + " --out " + (dir / "r1") + " --config tiny --steps 2");
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.output.find((dir / "bad.h5") + "[N000099A042]: class 42 is outside"), std::string::npos)
      << refused.output;
  auto skipped =
      run("train --data " + (dir / "bad.h5") + " --out " + (dir / "r2") + " --config tiny --steps 2 --skip-bad");
  EXPECT_EQ(skipped.code, 0) << skipped.output;
  EXPECT_NE(skipped.output.find("warning: skipping"), std::string::npos) << skipped.output;
  // Label conditioning reads the file's structure (the class count) before the data: the skipped
  // sequence is still named once.
  auto labelled = run("train --data " + (dir / "bad.h5") + " --out " + (dir / "r3") +
                      " --config tiny --steps 2 --skip-bad --condition label");
  EXPECT_EQ(labelled.code, 0) << labelled.output;
  const auto first = labelled.output.find("warning: skipping");
  ASSERT_NE(first, std::string::npos) << labelled.output;
  EXPECT_EQ(labelled.output.find("warning: skipping", first + 1), std::string::npos) << labelled.output;
}

TEST(Cli, CtrlCDuringTrainingSavesACheckpointThatResumes) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 8 --test 2 --frames 20").code, 0);
  const std::string train = std::string(ARFLOW_BINARY) + " train --data " + (dir / "d/synth_train.h5") + " --out " +
                            (dir / "run") + " --config tiny --steps 1000000 --save-every 1000000";
  // Start training, let it run, press Ctrl-C (SIGINT), collect its exit status.
  const std::string script =
      train + " > " + (dir / "log.txt") + " 2>&1 & pid=$!; sleep 5; kill -INT $pid; wait $pid; echo $?";
  FILE* pipe = popen(("sh -c '" + script + "'").c_str(), "r");
  char buffer[64] = {0};
  ASSERT_NE(fgets(buffer, sizeof buffer, pipe), nullptr);
  pclose(pipe);
  EXPECT_EQ(std::atoi(buffer), 130) << read_file_bytes(dir / "log.txt");
  EXPECT_NE(read_file_bytes(dir / "log.txt").find("interrupted at step"), std::string::npos)
      << read_file_bytes(dir / "log.txt");
  auto saved = load_model(dir / "run");  // the checkpoint was written on Ctrl-C (no periodic save ran)
  EXPECT_GT(saved->step(), 0);
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir / "run"))
    files += e.path().string().find(".tmp-") != std::string::npos;
  EXPECT_EQ(files, 0);  // no temporary left behind
  // ... and the run resumes from it: 5 more steps, starting where Ctrl-C stopped it.
  const int64_t stopped = saved->step();
  auto resumed = run("train --data " + (dir / "d/synth_train.h5") + " --out " + (dir / "run") +
                     " --config tiny --steps " + std::to_string(stopped + 5) + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(load_model(dir / "run")->step(), stopped + 5);
}

namespace {
// A 4 MB tmpfs mounted on `folder` for the life of the object (root only); mounted() says whether.
class SmallDisk {
 public:
  explicit SmallDisk(const std::string& folder) : folder_(folder) {
    std::filesystem::create_directories(folder);
    if (::geteuid() != 0) {
      why_ = "not root";
      return;
    }
    if (::mount("tmpfs", folder.c_str(), "tmpfs", 0, "size=4m") != 0) {
      why_ = std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(folder_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  // Writes `name` until no more than `leave` bytes are free (0: until the disk is full); its size.
  size_t fill(const std::string& name, size_t leave = 0) const {
    FILE* f = std::fopen((folder_ + "/" + name).c_str(), "ab");
    std::vector<char> block(4096, 'x');
    size_t written = 0;
    while (std::filesystem::space(folder_).available > leave &&
           std::fwrite(block.data(), 1, block.size(), f) == block.size() && std::fflush(f) == 0)
      written += block.size();
    std::fclose(f);
    return written;
  }

 private:
  std::string folder_, why_;
  bool mounted_ = false;
};
int temporaries_in(const std::string& folder) {
  int n = 0;
  for (auto& e : std::filesystem::directory_iterator(folder))
    n += e.path().filename().string().find(".tmp-") != std::string::npos;
  return n;
}
}  // namespace

TEST(Cli, AFullDiskIsOneClearErrorAndTheLastCheckpointSurvives) {
  TempDir dir;
  SmallDisk disk(dir / "disk");
  if (!disk.mounted()) GTEST_SKIP() << "full-disk test needs to mount a tmpfs (" << disk.why() << ")";
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 8 --test 2 --frames 20").code, 0);
  const std::string run_dir = dir / "disk/run";
  const std::string train =
      "train --data " + (dir / "d/synth_train.h5") + " --out " + run_dir + " --config tiny --save-every 10";
  ASSERT_EQ(run(train + " --steps 10").code, 0);
  const std::string checkpoint = read_file_bytes(run_dir + "/model.pt");
  ASSERT_EQ(run("data --data " + (dir / "d/synth_train.h5") + " --key N000001A002 --out " + (dir / "pair.npy")).code,
            0);
  // Room for the log and config.json, not for the next checkpoint (1 MB), then no room at all.
  ASSERT_GT(disk.fill("filler", 512 * 1024), 0u);
  for (const std::string file : {"model.pt", "config.json"}) {
    auto full = run(train + " --steps 20 --resume");
    EXPECT_EQ(full.code, 2) << full.output;
    EXPECT_NE(full.output.find("arflow: error: " + run_dir + "/" + file + ": cannot write (No space left on device)"),
              std::string::npos)
        << full.output;
    EXPECT_EQ(count_of(full.output, "arflow: error"), 1) << full.output;
    EXPECT_EQ(read_file_bytes(run_dir + "/model.pt"), checkpoint) << "the previous checkpoint changed";
    EXPECT_NE(read_file_bytes(run_dir + "/config.json").find("\"tiny\""), std::string::npos);
    EXPECT_EQ(temporaries_in(run_dir), 0);
    disk.fill("filler");
  }
  // An output that does not fit: one error, no file, no temporary.
  auto sampled =
      run("sample --model " + run_dir + " --actor " + (dir / "pair.npy") + " --out " + (dir / "disk/out.npy"));
  EXPECT_NE(sampled.code, 0) << sampled.output;
  EXPECT_NE(sampled.output.find("No space left on device"), std::string::npos) << sampled.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "disk/out.npy"));
  EXPECT_EQ(temporaries_in(dir / "disk"), 0);
  // Space again: the run resumes from the surviving checkpoint and finishes, every step logged once.
  std::filesystem::remove(dir / "disk/filler");
  auto resumed = run(train + " --steps 20 --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(load_model(run_dir)->step(), 20);
  std::ifstream log(run_dir + "/log.jsonl");
  std::vector<int> steps;
  for (std::string line; std::getline(log, line);) steps.push_back(nlohmann::json::parse(line)["step"].get<int>());
  EXPECT_EQ(steps, (std::vector<int>{5, 10, 15, 20}));
}

TEST(Cli, RecognizerTrainsAndEvalPrintsThePaperTable) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 24 --test 8 --frames 30").code, 0);
  const std::string train = dir / "d/synth_train.h5", test = dir / "d/synth_test.h5", rec = dir / "rec",
                    model = dir / "run";
  auto r = run("recognizer train --data " + train + " --test " + test + " --out " + rec + " --config tiny --steps 6");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("108362 parameters"), std::string::npos) << r.output;  // width 16, 10 classes
  EXPECT_NE(r.output.find("held-out accuracy on " + test), std::string::npos) << r.output;
  // Resumed with --steps alone, it trains on with its own config (before, --config defaulted to paper
  // and the resume was refused).
  auto more = run("recognizer train --data " + train + " --out " + rec + " --steps 8 --resume");
  ASSERT_EQ(more.code, 0) << more.output;
  const auto rec_config = nlohmann::json::parse(read_file_bytes(rec + "/config.json"));
  EXPECT_EQ(rec_config["name"], "tiny");
  EXPECT_EQ(rec_config["train"]["steps"].get<int>(), 8);
  ASSERT_EQ(run("train --data " + train + " --out " + model + " --config tiny --steps 4").code, 0);
  // A resume of the other kind of run is refused in one line, naming the command that continues it.
  const auto generator_on_recognizer = run("train --data " + train + " --out " + rec + " --steps 9 --resume");
  EXPECT_EQ(generator_on_recognizer.code, 2) << generator_on_recognizer.output;
  EXPECT_NE(generator_on_recognizer.output.find("is a recognizer run: continue it with arflow recognizer train"),
            std::string::npos)
      << generator_on_recognizer.output;
  const auto recognizer_on_generator =
      run("recognizer train --data " + train + " --out " + model + " --steps 9 --resume");
  EXPECT_EQ(recognizer_on_generator.code, 2) << recognizer_on_generator.output;
  EXPECT_NE(recognizer_on_generator.output.find("not a recognizer: continue it with arflow train --resume"),
            std::string::npos)
      << recognizer_on_generator.output;
  // The recognizer of the generated person alone: a pair recognizer is refused in its place, and
  // one that sees the actor is refused for forward generation (the reactor is generated).
  const std::string alone = dir / "alone", actor_alone = dir / "actor_alone";
  ASSERT_EQ(
      run("recognizer train --data " + train + " --out " + alone + " --config tiny --steps 4 --sees reactor").code, 0);
  ASSERT_EQ(
      run("recognizer train --data " + train + " --out " + actor_alone + " --config tiny --steps 2 --sees actor").code,
      0);
  EXPECT_EQ(nlohmann::json::parse(read_file_bytes(alone + "/config.json"))["model"]["sees"], "reactor");
  for (const std::string& wrong : {rec, actor_alone}) {
    auto refused = run("eval --model " + model + " --data " + test + " --recognizer " + rec + " --alone-recognizer " +
                       wrong + " --samples 4 --repeats 1");
    EXPECT_EQ(refused.code, 2) << refused.output;
    EXPECT_NE(refused.output.find("--alone-recognizer: sees '"), std::string::npos) << refused.output;
  }
  auto e = run("eval --model " + model + " --data " + test + " --recognizer " + rec + " --train-data " + train +
               " --alone-recognizer " + alone + " --samples 12 --repeats 2 --halves 40 --json " + (dir / "e.json") +
               " --features " + (dir / "f"));
  ASSERT_EQ(e.code, 0) << e.output;
  for (const char* column : {"FID", "FID paired", "Acc alone", "Div", "MModality", "IF %", "IV cm3", "Skate cm", "Real",
                             "halves of the test persons"})
    EXPECT_NE(e.output.find(column), std::string::npos) << column << "\n" << e.output;
  auto j = nlohmann::json::parse(read_file_bytes(dir / "e.json"));
  ASSERT_EQ(j["rows"].size(), 4u);  // Real, the model, the two trivial baselines (a training set is given)
  EXPECT_EQ(j["rows"][2]["name"], "baseline: mirrored known person");
  EXPECT_EQ(j["rows"][3]["name"], "baseline: mean partner");
  for (const char* metric : {"fid", "fid_paired", "accuracy", "accuracy_alone", "diversity", "multimodality",
                             "if_percent", "iv_cm3", "skate_cm", "jitter_mm"})
    for (const char* part : {"mean", "ci95", "regennet_pm"})
      EXPECT_TRUE(j["rows"][1][metric][part].is_number()) << metric << " " << part;
  // Every row, Real's included, has the FID against the one reference and the bounds of the
  // half-samples of the persons; Real has no paired FID (it is the truth the others are paired with).
  for (size_t row = 0; row < 4; ++row) {
    EXPECT_TRUE(j["rows"][row]["fid"]["mean"].is_number()) << row;
    EXPECT_TRUE(j["rows"][row]["accuracy_alone"]["mean"].is_number()) << row;
    const auto bounds = j["rows"][row]["fid"]["persons95"];
    ASSERT_TRUE(bounds.is_array()) << row;
    EXPECT_LE(bounds[0].get<double>(), bounds[1].get<double>()) << row;
  }
  EXPECT_TRUE(j["rows"][0]["fid_paired"].is_null());
  EXPECT_EQ(j["reference"], train);
  EXPECT_EQ(j["halves"], 40);
  EXPECT_EQ(j["repeats"], 2);
  EXPECT_EQ(j["samples"], 12);
  // The features written are the ones the FIDs were computed from: recompute both from them.
  auto real = read_npy(dir / "f/real.npy"), generated = read_npy(dir / "f/generated.npy");
  auto reference = read_npy(dir / "f/reference.npy").to(torch::kFloat64);
  ASSERT_EQ(real.sizes(), (std::vector<int64_t>{2, 12, 16}));
  ASSERT_EQ(reference.sizes(), (std::vector<int64_t>{24, 16}));  // every training pair
  ASSERT_EQ(read_npy(dir / "f/labels.npy").sizes(), (std::vector<int64_t>{2, 12}));
  auto fid = [](const torch::Tensor& a, const torch::Tensor& b) {
    auto ca = torch::cov(a.t()), cb = torch::cov(b.t());       // unbiased, as np.cov
    auto eig = torch::linalg::eigvals(torch::matmul(ca, cb));  // tr sqrt(ca cb) from the eigenvalues of ca cb
    const double tr_root = torch::real(eig).clamp_min(0).sqrt().sum().item<double>();
    return ((a.mean(0) - b.mean(0)).pow(2).sum() + ca.trace() + cb.trace()).item<double>() - 2 * tr_root;
  };
  std::vector<double> paired, against_reference;
  for (int i = 0; i < 2; ++i) {
    auto b = generated[i].to(torch::kFloat64);
    paired.push_back(fid(real[i].to(torch::kFloat64), b));
    against_reference.push_back(fid(reference, b));
  }
  EXPECT_NEAR(j["rows"][1]["fid_paired"]["mean"].get<double>(), (paired[0] + paired[1]) / 2,
              1e-3 * std::max(1.0, std::abs(paired[0])));
  EXPECT_NEAR(j["rows"][1]["fid"]["mean"].get<double>(), (against_reference[0] + against_reference[1]) / 2,
              1e-3 * std::max(1.0, std::abs(against_reference[0])));
  // The Real row depends on the seed alone: a deterministic generation (beta 0 draws no noise from
  // the generator diversity's pairs come from; the default 0.001 does) leaves it as it was, and
  // changes the generated row.
  auto deterministic = run("eval --model " + model + " --data " + test + " --recognizer " + rec + " --train-data " +
                           train + " --samples 12 --repeats 2 --halves 40 --beta 0 --json " + (dir / "e2.json"));
  ASSERT_EQ(deterministic.code, 0) << deterministic.output;
  auto j2 = nlohmann::json::parse(read_file_bytes(dir / "e2.json"));
  for (const char* metric : {"fid", "accuracy", "diversity", "multimodality"})
    EXPECT_EQ(j2["rows"][0][metric]["mean"].get<double>(), j["rows"][0][metric]["mean"].get<double>()) << metric;
  EXPECT_TRUE(j2["rows"][1]["accuracy_alone"].is_null());  // no --alone-recognizer
  // Both runs drew the same halves of the persons (one seed, one test set): Real's statistics half
  // by half are the same, so two runs' rows can be compared half by half (scripts/tables.py).
  ASSERT_EQ(j["rows"][0]["fid"]["halves"].size(), 40u);
  EXPECT_EQ(j2["rows"][0]["fid"]["halves"], j["rows"][0]["fid"]["halves"]);
  EXPECT_NE(j2["rows"][1]["fid"]["halves"], j["rows"][1]["fid"]["halves"]);
  EXPECT_NE(j2["rows"][1]["diversity"]["mean"].get<double>(), j["rows"][1]["diversity"]["mean"].get<double>());
}

TEST(Cli, EvalRefusesAMismatchedMissingOrForeignRecognizer) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 12 --test 4 --frames 30").code, 0);
  const std::string train = dir / "d/synth_train.h5", test = dir / "d/synth_test.h5", model = dir / "run";
  ASSERT_EQ(run("train --data " + train + " --out " + model + " --config tiny --steps 2").code, 0);
  // A recognizer of 2 classes against a 10-class test set.
  std::vector<RawSequence> two;
  for (int i = 0; i < 6; ++i)
    two.push_back({"N" + std::string(5, '0') + std::to_string(i) + "A00" + std::to_string(1 + i % 2),
                   torch::randn({30, kNumRows, 6}) * 0.1,
                   i % 2,
                   {}});
  write_dataset(dir / "two.h5", {"a", "b"}, two);
  auto two_classes =
      run("recognizer train --data " + (dir / "two.h5") + " --out " + (dir / "rec2") + " --config tiny --steps 2");
  ASSERT_EQ(two_classes.code, 0) << two_classes.output;
  auto mismatch =
      run("eval --model " + model + " --data " + test + " --recognizer " + (dir / "rec2") + " --samples 4 --repeats 1");
  EXPECT_EQ(mismatch.code, 2);
  EXPECT_NE(mismatch.output.find("arflow: error: --recognizer: was trained on 2 classes"), std::string::npos)
      << mismatch.output;
  auto missing =
      run("eval --model " + model + " --data " + test + " --recognizer " + (dir / "nothing") + " --samples 4");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("arflow: error: "), std::string::npos) << missing.output;
  auto foreign = run("eval --model " + model + " --data " + test + " --recognizer " + model + " --samples 4");
  EXPECT_EQ(foreign.code, 2);
  EXPECT_NE(foreign.output.find("not a recognizer"), std::string::npos) << foreign.output;
  // A dataset whose keys carry no label.
  write_dataset(dir / "nolabel.h5", {}, {{"walking", torch::zeros({30, kNumRows, 6}), 0, {}}});
  auto unlabelled =
      run("recognizer train --data " + (dir / "nolabel.h5") + " --out " + (dir / "rec3") + " --config tiny");
  EXPECT_EQ(unlabelled.code, 2);
  EXPECT_EQ(unlabelled.output.rfind("arflow: error: ", 0), 0u) << unlabelled.output;
  auto features =
      run("eval --model " + model + " --data " + test + " --train-data " + train + " --features " + (dir / "f"));
  EXPECT_EQ(features.code, 2);
  EXPECT_NE(features.output.find("--features: needs --recognizer"), std::string::npos) << features.output;
}

TEST(Cli, BaselineTrainsSamplesAndRefusesReverseAndGuidance) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 12 --test 4 --frames 30").code, 0);
  const std::string data = dir / "d/synth_train.h5", runp = dir / "base";
  auto t = run("train --method regennet --data " + data + " --out " + runp + " --config tiny --steps 4");
  ASSERT_EQ(t.code, 0) << t.output;
  EXPECT_NE(t.output.find("the regennet baseline tiny"), std::string::npos) << t.output;
  ASSERT_EQ(run("data --data " + data + " --key N000001A002 --out " + (dir / "pair.npy")).code, 0);
  auto s = run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --out " + (dir / "out.npy") +
               " --guidance none --beta 0 --count 2 --seed 3");
  ASSERT_EQ(s.code, 0) << s.output;
  auto out = read_npy(dir / "out.npy");
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{2, 30, 56, 6}));
  EXPECT_TRUE(torch::isfinite(out).all().item<bool>());
  EXPECT_GT((out[0] - out[1]).abs().max().item<float>(), 1e-4);  // ancestral sampling: two draws differ
  ASSERT_EQ(run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --out " + (dir / "again.npy") +
                " --guidance none --beta 0 --count 2 --seed 3")
                .code,
            0);
  EXPECT_EQ(max_abs_diff(read_npy(dir / "again.npy"), out), 0.0);  // the seed fixes the noise
  auto reverse = run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --out " + (dir / "r.npy") +
                     " --guidance none --beta 0 --reverse");
  EXPECT_EQ(reverse.code, 2);
  EXPECT_NE(reverse.output.find("cannot generate the actor"), std::string::npos) << reverse.output;
  // The defaults (RE-GUID, beta) become what the baseline supports, said in one line; a guidance
  // flag given on purpose is still refused.
  auto defaults =
      run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --out " + (dir / "d.npy") + " --seed 3");
  ASSERT_EQ(defaults.code, 0) << defaults.output;
  EXPECT_NE(defaults.output.find("using --guidance none --beta 0"), std::string::npos) << defaults.output;
  ASSERT_EQ(run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --out " + (dir / "e.npy") +
                " --guidance none --beta 0 --seed 3")
                .code,
            0);
  EXPECT_EQ(max_abs_diff(read_npy(dir / "d.npy"), read_npy(dir / "e.npy")), 0.0);  // as if they were given
  auto guided = run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --out " + (dir / "g.npy") +
                    " --guidance re-guid");
  EXPECT_EQ(guided.code, 2);
  EXPECT_NE(guided.output.find("guidance none, beta 0"), std::string::npos) << guided.output;
  auto ev =
      run("eval --model " + runp + " --data " + (dir / "d/synth_test.h5") + " --train-data " + data + " --samples 4");
  ASSERT_EQ(ev.code, 0) << ev.output;
  EXPECT_NE(ev.output.find("using --guidance none --beta 0"), std::string::npos) << ev.output;
  // arflow pack: the sampling weights alone, a run of its own that samples the same.
  ASSERT_EQ(run("pack --model " + runp + " --out " + (dir / "packed")).code, 0);
  EXPECT_LT(std::filesystem::file_size(dir / "packed/model.pt"), std::filesystem::file_size(runp + "/model.pt"));
  ASSERT_EQ(run("sample --model " + (dir / "packed") + " --actor " + (dir / "pair.npy") + " --out " + (dir / "p.npy") +
                " --seed 3")
                .code,
            0);
  EXPECT_EQ(max_abs_diff(read_npy(dir / "p.npy"), read_npy(dir / "d.npy")), 0.0);
  EXPECT_EQ(run("pack --model " + runp + " --out " + runp).code, 2);
  // Several --model: the mean of their weights; of a run and its own packed copy, the same weights.
  auto mean = run("pack --model " + runp + " --model " + (dir / "packed") + " --out " + (dir / "mean"));
  ASSERT_EQ(mean.code, 0) << mean.output;
  EXPECT_NE(mean.output.find("the mean of 2 runs' weights"), std::string::npos) << mean.output;
  ASSERT_EQ(run("sample --model " + (dir / "mean") + " --actor " + (dir / "pair.npy") + " --out " + (dir / "m.npy") +
                " --seed 3")
                .code,
            0);
  EXPECT_EQ(max_abs_diff(read_npy(dir / "m.npy"), read_npy(dir / "d.npy")), 0.0);
  auto steps = run("sample --model " + runp + " --actor " + (dir / "pair.npy") + " --out " + (dir / "g.npy") +
                   " --guidance none --beta 0 --steps 999");
  EXPECT_EQ(steps.code, 2);
  EXPECT_NE(steps.output.find("respacing"), std::string::npos) << steps.output;
  // arflow bench accepts the baseline run: the generation-by-steps table alone.
  auto bench = run("--threads 1 bench --quick --model " + runp + " --json " + (dir / "bench.json"));
  ASSERT_EQ(bench.code, 0) << bench.output;
  EXPECT_NE(bench.output.find("generation by steps only"), std::string::npos) << bench.output;
  EXPECT_EQ(bench.output.find("streaming, 1 session"), std::string::npos) << bench.output;
  auto j = nlohmann::json::parse(read_file_bytes(dir / "bench.json"));
  ASSERT_EQ(j["by_steps"].size(), 1u) << j.dump();
  EXPECT_GT(j["by_steps"].begin().value()["ms_per_frame"]["5"].get<double>(), 0) << j.dump();
}

#include "role_annotation.h"

// The role classifier of the test below (one thread). Release: the small config for 200 steps,
// measured to reach >= 90% per-frame accuracy on the test sequences with room to spare. Under
// AddressSanitizer (make test-asan) every LibTorch tensor over 128 KB is a fresh mmap of ASan's
// allocator, page-faulted in and unmapped again: the small config's step takes 7 s there (0.5 s in
// Release), the tiny one's 1 s (docs/reliability.md). So the sanitized build trains the tiny config
// briefly and checks the same paths for memory errors, not the classifier's accuracy.
#ifdef __SANITIZE_ADDRESS__
constexpr bool kSanitized = true;
constexpr const char* kRoleClassifier = " --config tiny --steps 40";
#else
constexpr bool kSanitized = false;
constexpr const char* kRoleClassifier = " --config small --steps 200";
#endif

// Role switching end to end (issue #15, docs/roles.md): the data, the role classifier, sample
// --roles auto following the annotation, eval --roles (Tab. B.6's columns), and the refusals.
TEST(Cli, RoleSwitchingDataClassifierSampleAndEval) {
  TempDir dir;
  ASSERT_EQ(run("synth --role-switching --out " + (dir / "r") + " --train 60 --test 3 --frames 30").code, 0);
  const std::string roles_train = dir / "r/roles_train.h5", roles_test = dir / "r/roles_test.h5", rc = dir / "rc";
  const auto test = read_dataset(roles_test);
  ASSERT_EQ(test.sequences.size(), 3u);
  for (const auto& seq : test.sequences) {
    EXPECT_GE(seq.motion.size(0), 90);  // 3 or 4 segments of 30: two switches at least
    EXPECT_EQ(seq.attributes.at("segment_frames"), 30);
    EXPECT_GT(seq.attributes.at("switch_2"), seq.attributes.at("switch_1"));
  }
  auto trained = run("recognizer train --roles --data " + roles_train + " --test " + roles_test + " --out " + rc +
                     kRoleClassifier + " --window 12 --hold 2 --seed 1");
  ASSERT_EQ(trained.code, 0) << trained.output;
  EXPECT_NE(trained.output.find("held-out per-frame role accuracy"), std::string::npos) << trained.output;
  EXPECT_TRUE(std::filesystem::exists(rc + "/roles.json"));
  // A model to generate with: unconstrained, reverse-capable (tiny preset on the plain benchmark).
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 12 --test 2 --frames 30").code, 0);
  const std::string model = dir / "run";
  ASSERT_EQ(run("train --data " + (dir / "d/synth_train.h5") + " --out " + model + " --config tiny --steps 2").code, 0);
  // sample --roles auto on a clean test sequence: the chosen direction is the annotation's
  // (forward where A acts) on at least 90% of the frames.
  const auto& seq = test.sequences[0];
  auto sampled = run("sample --model " + model + " --actor " + roles_test + " --key " + seq.key +
                     " --roles auto --role-classifier " + rc + " --out " + (dir / "p.npy") + " --roles-out " +
                     (dir / "dir.npy") + " --guidance none");
  ASSERT_EQ(sampled.code, 0) << sampled.output;
  const auto pair = read_npy(dir / "p.npy"), chosen = read_npy(dir / "dir.npy");
  ASSERT_EQ(pair.sizes(), seq.motion.sizes());
  EXPECT_EQ(max_abs_diff(pair.narrow(-1, 0, 3), seq.motion.narrow(-1, 0, 3)), 0);  // the given person, untouched
  const auto truth = acting_person(seq, "seq");  // 1 where B acts, i.e. A reacts: reverse
  const double agree = (chosen == truth).to(torch::kFloat64).mean().item<double>();
  std::cout << "sample --roles auto follows the annotation on " << 100 * agree << "% of " << truth.numel()
            << " frames\n";
  // stream --roles auto: the classifier decides live, frame by frame, and the partner is sample's.
  {
    std::ofstream in(dir / "a.f32", std::ios::binary);
    auto a = seq.motion.narrow(-1, 0, 3).contiguous();
    in.write(reinterpret_cast<const char*>(a.data_ptr<float>()), a.numel() * 4);
  }
  auto live = arflow::testing::run_shell("(" + std::string(ARFLOW_BINARY) + " stream --format f32 --model " + model +
                                         " --roles auto --role-classifier " + rc + " --guidance none < " +
                                         (dir / "a.f32") + " > " + (dir / "live.f32") + ")");
  ASSERT_EQ(live.code, 0) << live.output;
  auto live_bytes = read_file_bytes(dir / "live.f32");
  ASSERT_EQ(int64_t(live_bytes.size()), seq.motion.size(0) * 672);
  EXPECT_LT(
      arflow::testing::motion_diff(torch::from_blob(live_bytes.data(), {seq.motion.size(0), 56, 3}, torch::kFloat32),
                                   pair.narrow(-1, 3, 3)),
      1e-4);
  const int64_t switches =
      (chosen.narrow(0, 1, chosen.size(0) - 1) != chosen.narrow(0, 0, chosen.size(0) - 1)).sum().item<int64_t>();
  EXPECT_NE(live.output.find(", " + std::to_string(switches) + " role switches;"), std::string::npos) << live.output;
  EXPECT_EQ(run("stream --model " + model + " --roles auto").code, 2);             // no classifier
  EXPECT_EQ(run("stream --model " + model + " --role-classifier " + rc).code, 2);  // no --roles
  if (!kSanitized) {  // the classifier's quality: Release only (see kRoleClassifier)
    EXPECT_GE(agree, 0.9);
    EXPECT_GT(chosen.sum().item<int64_t>(), 0);  // both directions were used
    EXPECT_LT(chosen.sum().item<int64_t>(), truth.numel());
  }
  // eval --roles: Tab. B.6's columns, Real first, and the classifier's accuracy
  auto rec = dir / "rec";
  ASSERT_EQ(
      run("recognizer train --data " + (dir / "d/synth_train.h5") + " --out " + rec + " --config tiny --steps 2").code,
      0);
  auto e = run("eval --roles auto --role-classifier " + rc + " --model " + model + " --data " + roles_test +
               " --recognizer " + rec + " --train-data " + roles_train + " --guidance none --json " + (dir / "e.json"));
  ASSERT_EQ(e.code, 0) << e.output;
  for (const char* column : {"FID", "Div", "MModality", "IF %", "IV cm3", "jump m/frm", "Real",
                             "ARFlow, role switching", "role classifier per-frame accuracy"})
    EXPECT_NE(e.output.find(column), std::string::npos) << column << "\n" << e.output;
  auto j = nlohmann::json::parse(read_file_bytes(dir / "e.json"));
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_TRUE(j["rows"][1]["fid"].is_number());
  EXPECT_TRUE(j["role_accuracy"]["held"].is_number());
  // The Real row depends on the seed alone, not on the generation: the diffusion baseline draws
  // its noise from the generator that diversity's pairs come from, and leaves the row as it was.
  const std::string baseline = dir / "base";
  ASSERT_EQ(run("train --method regennet --data " + (dir / "d/synth_train.h5") + " --out " + baseline +
                " --config tiny --steps 2")
                .code,
            0);
  auto eb = run("eval --roles forward --model " + baseline + " --data " + roles_test + " --recognizer " + rec +
                " --train-data " + roles_train + " --guidance none --beta 0 --json " + (dir / "eb.json"));
  ASSERT_EQ(eb.code, 0) << eb.output;
  auto jb = nlohmann::json::parse(read_file_bytes(dir / "eb.json"));
  for (const char* metric : {"fid", "accuracy", "diversity", "multimodality", "iv_cm3"})
    EXPECT_EQ(jb["rows"][0][metric].get<double>(), j["rows"][0][metric].get<double>()) << metric;
  // Refusals: one line, exit 2.
  for (const std::string& bad :
       {"sample --model " + model + " --actor " + roles_test + " --key " + seq.key + " --roles sideways --out " +
            (dir / "x.npy"),
        "sample --model " + model + " --actor " + roles_test + " --key " + seq.key + " --roles auto --out " +
            (dir / "x.npy"),
        "sample --model " + model + " --actor " + roles_test + " --key " + seq.key +
            " --roles forward --reverse --out " + (dir / "x.npy"),
        "sample --model " + model + " --actor " + roles_test + " --key " + seq.key +
            " --roles auto --role-classifier " + rec + " --out " +
            (dir / "x.npy"),  // a recognizer that is not a role classifier
        "recognizer train --roles --data " + (dir / "d/synth_train.h5") + " --out " + (dir / "rc2") +
            " --config tiny",  // no annotation
        "eval --roles auto --model " + model + " --data " + roles_test + " --recognizer " + rec,
        "eval --roles forward --reverse --model " + model + " --data " + roles_test + " --recognizer " + rec,
        "recognizer train --data " + roles_train + " --out " + (dir / "rc3") +
            " --config tiny --window 12"}) {  // no --roles
    auto r = run(bad);
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.output;
    EXPECT_NE(r.output.find("arflow: error:"), std::string::npos) << bad << "\n" << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x.npy"));
}

TEST(Cli, TheShippedModelAndRecognizerGiveTheReadmesOneLineEvaluation) {
  // models/synth-small with models/synth-recognizer (README): both load, and the table has its rows.
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 20 --test 10 --seed 11").code, 0);
  const std::string models = std::string(ARFLOW_SOURCE_DIR) + "/models";
  auto e = run("eval --model " + models + "/synth-small --recognizer " + models + "/synth-recognizer --data " +
               (dir / "d/synth_test.h5") + " --train-data " + (dir / "d/synth_train.h5") +
               " --samples 10 --repeats 1 --json " + (dir / "e.json"));
  ASSERT_EQ(e.code, 0) << e.output;
  auto j = nlohmann::json::parse(read_file_bytes(dir / "e.json"));
  ASSERT_EQ(j["rows"].size(), 4u);
  EXPECT_NE(j["recognizer"].get<std::string>().find("small"), std::string::npos);
  EXPECT_GE(j["rows"][0]["accuracy"]["mean"].get<double>(), 0.8);  // the shipped recognizer knows the real pairs
}

// The shipped model at its folder's sampling (sampling.json: smoothing 0.7 and the foot lock since
// 2026-12-25) on 20 actors it was neither trained nor chosen on: its reactors shake at most 2.5x
// the real ones and their feet slide at most 3x the real ones' (issue #49's target). Without the
// smoothing (--smoothing 0) the same run gave 17.7 mm/frame^2 against the real 3.55 (5x) and
// 0.835 cm; with it and without the lock (--foot-lock off) 0.50 cm against a bound of 0.076, and
// fails (ARFLOW_QUALITY_FLAGS=" --foot-lock off" appends the flags to the eval: seen failing so).
TEST(Cli, TheShippedModelsReactorsShakeAndSlideLessThanBefore) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 20 --test 20 --seed 11").code, 0);
  auto e = run("--threads 1 eval --model " + std::string(ARFLOW_SOURCE_DIR) + "/models/synth-small --data " +
               (dir / "d/synth_test.h5") + " --train-data " + (dir / "d/synth_train.h5") + " --samples 20 --json " +
               (dir / "e.json") +
               std::string(std::getenv("ARFLOW_QUALITY_FLAGS") ? std::getenv("ARFLOW_QUALITY_FLAGS") : ""));
  ASSERT_EQ(e.code, 0) << e.output;
  auto j = nlohmann::json::parse(read_file_bytes(dir / "e.json"));
  const auto& real = j["rows"][0];
  const auto& model = j["rows"][1];
  EXPECT_LE(model["jitter_mm"].get<double>(), 2.5 * real["jitter_mm"].get<double>()) << e.output;
  EXPECT_LE(model["skate_cm"].get<double>(), 3 * real["skate_cm"].get<double>()) << e.output;  // the foot lock
  EXPECT_LE(model["mpjpe_m"].get<double>(), 0.20) << e.output;  // and it still stands where reactors stand
}

TEST(Cli, AModelFoldersSamplingJsonSetsTheDefaultsAndAGivenFlagWins) {
  // The weights of models/synth-small in two folders, one with a sampling.json {"beta": 0.05}:
  // sample without --beta must equal the plain folder with --beta 0.05, differ from the plain
  // folder's default (0.001), and --beta 0.001 given to it must win; pack carries the file along;
  // a bad file is one clear error.
  TempDir dir;
  const std::string shipped = std::string(ARFLOW_SOURCE_DIR) + "/models/synth-small";
  const std::string own = dir / "own", plain = dir / "plain";
  for (const std::string& folder : {own, plain}) {
    std::filesystem::create_directories(folder);
    for (const char* name : {"config.json", "model.pt"})
      std::filesystem::copy_file(shipped + "/" + name, folder + "/" + name);
  }
  write_file_atomic(own + "/sampling.json", "{\"beta\": 0.05, \"comment\": \"measured in models/README.md\"}\n");
  write_npy(dir / "pair.npy", small_pair(12));
  auto sample = [&](const std::string& model, const std::string& flags, const std::string& out) {
    auto r = run("sample --model " + model + " --actor " + (dir / "pair.npy") + " --seed 3 --steps 2 --out " +
                 (dir / out) + flags);
    EXPECT_EQ(r.code, 0) << r.output;
    return std::make_pair(read_npy(dir / out), r.output);
  };
  auto [by_file, said] = sample(own, "", "file.npy");
  EXPECT_NE(said.find("sampling.json says: --beta 0.05"), std::string::npos) << said;
  auto [by_flag, unused1] = sample(plain, " --beta 0.05", "flag.npy");
  auto [by_default, unused2] = sample(plain, "", "default.npy");
  auto [overridden, unused3] = sample(own, " --beta 0.001", "overridden.npy");
  EXPECT_EQ(max_abs_diff(by_file, by_flag), 0.0);
  EXPECT_GT(max_abs_diff(by_file, by_default), 1e-4);
  EXPECT_EQ(max_abs_diff(overridden, by_default), 0.0);
  // beta_correlation, smoothing and foot_lock likewise: the file's value equals the flag's, and
  // differs from the folder without it (white noise; no smoothing; feet not held).
  for (const auto& [key, value, flag] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"beta_correlation", "0.97", "--beta-correlation 0.97"},
           {"smoothing", "0.7", "--smoothing 0.7"},
           {"foot_lock", "true", "--foot-lock on"}}) {
    write_file_atomic(own + "/sampling.json", "{\"beta\": 0.05, \"" + key + "\": " + value + "}\n");
    auto [with_file, said_with] = sample(own, "", key + "_file.npy");
    EXPECT_NE(said_with.find("--beta 0.05 " + flag), std::string::npos) << said_with;
    auto [with_flag, unused4] = sample(plain, " --beta 0.05 " + flag, key + "_flag.npy");
    EXPECT_EQ(max_abs_diff(with_file, with_flag), 0.0) << key;
    EXPECT_GT(max_abs_diff(with_file, by_file), 1e-4) << key;
  }
  auto [unlocked, unused5] = sample(own, " --foot-lock off", "unlocked.npy");  // the flag wins over the file's true
  EXPECT_EQ(max_abs_diff(unlocked, by_file), 0.0);
  write_file_atomic(own + "/sampling.json", "{\"beta\": 0.05, \"comment\": \"measured in models/README.md\"}\n");
  ASSERT_EQ(run("pack --model " + own + " --out " + (dir / "packed")).code, 0);
  EXPECT_EQ(read_file_bytes(dir / "packed/sampling.json"), read_file_bytes(own + "/sampling.json"));
  for (const std::string bad :
       {"{\"beta\": 2}", "{\"bta\": 0.05}", "{\"beta_correlation\": 1.5}", "{\"beta_correlation\": \"high\"}",
        "{\"smoothing\": 1}", "{\"foot_lock\": 1}", "{\"guidance\": \"sideways\"}", "[0.05]", "{"}) {
    write_file_atomic(own + "/sampling.json", bad);
    auto r = run("sample --model " + own + " --actor " + (dir / "pair.npy") + " --steps 2 --out " + (dir / "bad.npy"));
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.output;
    EXPECT_NE(r.output.find("sampling.json"), std::string::npos) << bad << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << bad << "\n" << r.output;
  }
}

// --lambda-vel, --vel-joints and --x0-joint-terms reach the run's config.json and its log (the x0 head's terms
// are logged only with the flag); reverse generation from an x1 run with the placement term but
// without the x0 head's terms warns, and from one with them it does not.
TEST(Cli, JointTermFlagsReachTheConfigAndTheLogAndReverseWarnsWithoutThem) {
  TempDir dir;
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 12 --test 2 --frames 30").code, 0);
  auto train = [&](const std::string& out, const std::string& flags) {
    auto r = run("train --data " + (dir / "d/synth_train.h5") + " --out " + (dir / out) +
                 " --config tiny --steps 10 --origin either --lambda-place 1" + flags);
    ASSERT_EQ(r.code, 0) << r.output;
  };
  train("with", " --lambda-vel 5 --vel-joints root --x0-joint-terms on");
  train("decay", " --lr-decay-from 5 --lr-final 0.5");
  train("without", " --frame-owner-token off");
  auto model_config = [&](const std::string& out) {
    return nlohmann::json::parse(read_file_bytes(dir / (out + "/config.json")))["model"];
  };
  EXPECT_TRUE(model_config("with")["frame_owner_token"].get<bool>());  // on by default with --origin either
  EXPECT_FALSE(model_config("without")["frame_owner_token"].get<bool>());
  auto config = [&](const std::string& out) {
    return nlohmann::json::parse(read_file_bytes(dir / (out + "/config.json")))["train"];
  };
  EXPECT_EQ(config("with")["lambda_vel"].get<double>(), 5.0);
  EXPECT_TRUE(config("with")["x0_joint_terms"].get<bool>());
  EXPECT_EQ(config("without")["lambda_vel"].get<double>(), 0.0);
  EXPECT_FALSE(config("without")["x0_joint_terms"].get<bool>());
  EXPECT_EQ(config("with")["vel_joints"].get<std::string>(), "root");
  EXPECT_EQ(config("without")["vel_joints"].get<std::string>(), "all");
  EXPECT_EQ(config("decay")["lr_decay_from"].get<int>(), 5);
  EXPECT_EQ(config("decay")["lr_final"].get<double>(), 0.5);
  EXPECT_EQ(config("without")["lr_decay_from"].get<int>(), -1);  // the preset's: constant
  // Resumed without the flags, the run keeps its schedule; with --lr-decay-from -1 it turns it off.
  auto resumed = run("train --data " + (dir / "d/synth_train.h5") + " --out " + (dir / "decay") +
                     " --config tiny --steps 15 --origin either --lambda-place 1 --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(config("decay")["lr_decay_from"].get<int>(), 5);
  EXPECT_EQ(config("decay")["lr_final"].get<double>(), 0.5);
  const auto last_lr = [&](const std::string& out) {
    std::ifstream log(dir / (out + "/log.jsonl"));
    std::string line, last;
    while (std::getline(log, line)) last = line;
    return nlohmann::json::parse(last)["lr"].get<double>();
  };
  // Step 15 (logged, tiny logs every 5): 1e-3 (0.5 + 0.25 (1 + cos(0.9 pi))) = 0.512e-3; 1e-3 if the
  // schedule were lost.
  EXPECT_NEAR(last_lr("decay"), 0.5122358709262116e-3, 1e-12);
  ASSERT_EQ(run("train --data " + (dir / "d/synth_train.h5") + " --out " + (dir / "decay") +
                " --config tiny --steps 20 --origin either --lambda-place 1 --resume --lr-decay-from -1")
                .code,
            0);
  EXPECT_EQ(config("decay")["lr_decay_from"].get<int>(), -1);
  EXPECT_DOUBLE_EQ(last_lr("decay"), 1e-3);
  // Resumed with no flag but --steps, a run trains on as it was started: its losses, origin and preset
  // from config.json (before, the preset's defaults replaced them: lambda_vel 0, origin actor).
  const auto before = nlohmann::json::parse(read_file_bytes(dir / "with/config.json"));
  const auto plain =
      run("train --data " + (dir / "d/synth_train.h5") + " --out " + (dir / "with") + " --steps 15 --resume");
  ASSERT_EQ(plain.code, 0) << plain.output;
  auto after = nlohmann::json::parse(read_file_bytes(dir / "with/config.json"));
  EXPECT_EQ(after["train"]["steps"].get<int>(), 15);
  after["train"]["steps"] = before["train"]["steps"];
  EXPECT_EQ(after, before) << after.dump(2);
  std::ifstream with_log(dir / "with/log.jsonl");
  std::string line, last_with;
  while (std::getline(with_log, line)) last_with = line;
  EXPECT_EQ(nlohmann::json::parse(last_with)["step"].get<int>(), 15);
  EXPECT_NE(last_with.find("\"l_vel_x0\""), std::string::npos) << last_with;
  const auto bad = run("train --data " + (dir / "d/synth_train.h5") + " --out " + (dir / "bad") +
                       " --config tiny --steps 10 --lr-final 2");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("--lr-final"), std::string::npos) << bad.output;
  const auto log_with = read_file_bytes(dir / "with/log.jsonl"),
             log_without = read_file_bytes(dir / "without/log.jsonl");
  for (const char* term : {"\"l_vel\"", "\"l_place_x0\"", "\"l_vel_x0\""}) {
    EXPECT_NE(log_with.find(term), std::string::npos) << term;
    EXPECT_EQ(log_without.find(term), std::string::npos) << term;
  }
  write_npy(dir / "pair.npy", small_pair(12));
  auto sample = [&](const std::string& out, const std::string& direction) {  // -> stderr
    auto r =
        run("sample --model " + (dir / out) + " --actor " + (dir / "pair.npy") + direction +
            " --guidance none --beta 0 --steps 2 --out " + (dir / (out + (direction.empty() ? "_f.npy" : "_r.npy"))));
    EXPECT_EQ(r.code, 0) << r.output;
    return r.output;
  };
  // The library names the config's fields, not the flags (docs/architecture.md).
  EXPECT_NE(sample("without", " --reverse").find("x0_joint_terms true trains that head"), std::string::npos);
  EXPECT_EQ(sample("with", " --reverse").find("x0_joint_terms true trains that head"), std::string::npos);
  EXPECT_NE(sample("with", "").find("for forward generation train with x0_joint_terms false"), std::string::npos);
  EXPECT_EQ(sample("without", "").find("x0_joint_terms"), std::string::npos);
}
