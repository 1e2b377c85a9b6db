// Training processes: data-parallel training (distributed.h), its collectives on two ranks, then
// the real binary: 2 processes equal 1 with the whole batch, resume across process counts, a killed
// worker, Ctrl-C, bad launches; and a single training process killed at random moments.
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <regex>
#include <thread>

#include "arflow/checkpoint.h"
#include "arflow/distributed.h"
#include "arflow/errors.h"
#include "arflow/model.h"
#include "baseline.h"
#include "files.h"
#include "launcher.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::count_of;
using arflow::testing::max_abs_diff;
using arflow::testing::Result;
using arflow::testing::run;
using arflow::testing::run_shell;
using arflow::testing::spawn;
using arflow::testing::TempDir;
using arflow::testing::wait_for_exit;
using arflow::testing::wait_for_file;

namespace {

// A TCP port nobody listens on now (the OS's choice).
int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t size = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  close(fd);
  return ntohs(address.sin_port);
}

// Runs fn(rank, communicator) as rank 0 here and rank 1 in a forked child, joined in one process
// group (Gloo's pairs do not connect between two ranks of one process). The child's failed
// expectations (printed by it) make its exit code 1.
void on_two_ranks(const std::function<void(int, Communicator&)>& fn) {
  DistributedOptions o;
  o.world_size = 2;
  o.master_port = free_port();
  o.timeout_s = 30;
  auto as_rank = [&](int r) {
    DistributedOptions mine = o;
    mine.rank = r;
    Communicator communicator(mine, torch::kCPU);
    fn(r, communicator);
  };
  std::fflush(stdout);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      as_rank(1);
    } catch (const std::exception& e) {
      std::printf("rank 1: %s\n", e.what());
      _exit(1);
    }
    std::fflush(stdout);
    _exit(::testing::Test::HasFailure() ? 1 : 0);
  }
  as_rank(0);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "rank 1 failed (its messages are above)";
}

}  // namespace

TEST(Communicator, SumsGradientsInBucketsAndKeepsTheUndefinedOnes) {
  // Three parameters, 12-byte buckets (one float32 [3] each); the third has no gradient anywhere,
  // the second only on rank 0.
  on_two_ranks([&](int r, Communicator& c) {
    auto a = torch::zeros({3}, torch::requires_grad()), b = torch::zeros({3}, torch::requires_grad()),
         u = torch::zeros({3}, torch::requires_grad());
    a.mutable_grad() = torch::full({3}, 1.0 + r);
    if (r == 0) b.mutable_grad() = torch::tensor({5.0f, 6.0f, 7.0f});
    GradientSum sum({a, b, u}, 12);
    EXPECT_EQ(sum.buckets(), 3);
    auto extras = torch::tensor({10.0 * (r + 1), 0.5}, torch::kFloat64);
    sum.run(c, extras);
    const std::vector<double> summed = {a.grad()[0].item<double>(), a.grad()[2].item<double>(),
                                        b.grad()[1].item<double>(), extras[0].item<double>(), extras[1].item<double>()};
    EXPECT_EQ(summed, (std::vector<double>{3, 3, 6, 30, 1})) << "rank " << r;
    EXPECT_FALSE(u.grad().defined()) << "rank " << r;
    EXPECT_TRUE(b.grad().defined()) << "rank " << r;  // defined on one rank: 0 on the other, summed
  });
}

TEST(Communicator, BroadcastsModulesAndFiles) {
  TempDir dir;
  write_file_atomic(dir / "root.bin", std::string("checkpoint\0bytes", 16));
  on_two_ranks([&](int r, Communicator& c) {
    torch::manual_seed(100 + r);  // different weights and BatchNorm statistics per rank
    torch::nn::Sequential net(torch::nn::Linear(4, 3), torch::nn::BatchNorm1d(3));
    if (r == 0) net->forward(torch::randn({8, 4}));  // running statistics on rank 0 only
    broadcast_module(c, *net);
    torch::manual_seed(100);
    torch::nn::Sequential expected(torch::nn::Linear(4, 3), torch::nn::BatchNorm1d(3));
    expected->forward(torch::randn({8, 4}));
    double d = 0;
    auto p = net->parameters(), q = expected->parameters();
    for (size_t i = 0; i < p.size(); ++i) d = std::max(d, max_abs_diff(p[i], q[i]));
    auto bp = net->buffers(), bq = expected->buffers();
    for (size_t i = 0; i < bp.size(); ++i) d = std::max(d, max_abs_diff(bp[i], bq[i]));
    EXPECT_EQ(d, 0.0) << "rank " << r;
    broadcast_file(c, dir / "root.bin", dir / ("copy" + std::to_string(r) + ".bin"));
  });
  EXPECT_EQ(read_file_bytes(dir / "copy1.bin"), std::string("checkpoint\0bytes", 16));
  EXPECT_FALSE(std::filesystem::exists(dir / "copy0.bin"));  // the root's own file is not copied
}

TEST(DistributedOptions, ReadTheTorchrunEnvironmentAndRefuseBadOnes) {
  for (const char* v :
       {"RANK", "WORLD_SIZE", "LOCAL_RANK", "MASTER_ADDR", "MASTER_PORT", "ARFLOW_AGENT_STORE", "ARFLOW_LAUNCHED"})
    unsetenv(v);
  EXPECT_FALSE(distributed_options(-1, -1, "", 300).active());
  setenv("RANK", "1", 1);
  setenv("WORLD_SIZE", "4", 1);
  setenv("MASTER_ADDR", "10.0.0.7", 1);
  setenv("MASTER_PORT", "29612", 1);
  auto o = distributed_options(-1, -1, "", 60);
  EXPECT_EQ(o.rank, 1);
  EXPECT_EQ(o.world_size, 4);
  EXPECT_EQ(o.local_rank, 1);
  EXPECT_EQ(o.master_addr, "10.0.0.7");
  EXPECT_EQ(o.master_port, 29612);
  EXPECT_TRUE(o.port_given);
  o = distributed_options(3, -1, "host:1234", 60);  // flags win
  EXPECT_EQ(o.rank, 3);
  EXPECT_EQ(o.master_addr, "host");
  EXPECT_EQ(o.master_port, 1234);
  EXPECT_THROW(distributed_options(4, -1, "", 60), UserError);       // rank >= world size
  EXPECT_THROW(distributed_options(-1, -1, "host", 60), UserError);  // no port
  EXPECT_THROW(distributed_options(-1, -1, "", 0), UserError);       // timeout
  setenv("MASTER_PORT", "70000", 1);
  EXPECT_THROW(distributed_options(-1, -1, "", 60), UserError);
  setenv("MASTER_PORT", "29612", 1);
  unsetenv("RANK");
  EXPECT_THROW(distributed_options(-1, -1, "", 60), UserError);  // WORLD_SIZE without RANK
  setenv("RANK", "x", 1);
  EXPECT_THROW(distributed_options(-1, -1, "", 60), UserError);
  unsetenv("WORLD_SIZE");
  setenv("RANK", "0", 1);
  EXPECT_THROW(distributed_options(-1, -1, "", 60), UserError);  // RANK without WORLD_SIZE
  for (const char* v : {"RANK", "MASTER_ADDR", "MASTER_PORT"}) unsetenv(v);
}

// ---------------------------------------------------------------- through the binary

namespace {

// A tiny run folder's trained network ("model"), any method.
std::vector<torch::Tensor> trained_weights(const std::string& dir) {
  const Config config = read_run_config(dir);
  std::shared_ptr<torch::nn::Module> net = ARFlowNet(config.model).ptr();
  if (config.method == "regennet") net = RegenNet(config.model).ptr();
  load_checkpoint(dir + "/model.pt", config, {{"model", net.get()}}, nullptr, false);
  return net->parameters();
}
double weights_diff(const std::string& a, const std::string& b) {
  auto p = trained_weights(a), q = trained_weights(b);
  double d = 0;
  for (size_t i = 0; i < p.size(); ++i) d = std::max(d, max_abs_diff(p[i], q[i]));
  return d;
}

// 40 sequences of 40 frames and a tiny config without dropout (dropout masks are each rank's own
// stream, docs/training.md) at lr 1e-4: at 1e-3 two single-process runs that differ only in their
// thread count already drift 1e-2 apart in 20 steps (Adam amplifies float rounding), at 1e-4 3e-6.
class DataParallel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    auto synth = run("synth --out " + (*dir_ / "d") + " --train 40 --test 8 --frames 40");
    ASSERT_EQ(synth.code, 0) << synth.output;
    std::ofstream(*dir_ / "tiny0.json")
        << R"({"name": "tiny0", "model": {"layers": 2, "d_model": 32, "heads": 2, "ff": 64, "max_frames": 300, "dropout": 0},
              "train": {"lr": 1e-4, "warmup": 5, "batch": 16, "log_every": 5, "save_every": 10, "steps": 20}})";
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string path(const std::string& name) { return *dir_ / name; }
  // ARFLOW_TEST_DEVICE=cuda runs these trainings on the GPU (NCCL where LibTorch has it): the
  // equivalence check of a CUDA machine (bench/data_parallel_cuda.sh).
  static std::string device() {
    const char* d = std::getenv("ARFLOW_TEST_DEVICE");
    return d && *d ? std::string(" --device ") + d : "";
  }
  static Result train(const std::string& out, const std::string& more) {
    return run("train --data " + path("d/synth_train.h5") + " --config " + path("tiny0.json") + " --out " + path(out) +
               " " + more + device());
  }
  static TempDir* dir_;
};
TempDir* DataParallel::dir_ = nullptr;

}  // namespace

TEST_F(DataParallel, TwoProcessesOfHalfTheBatchEqualOneWithTheWholeBatch) {
  for (std::string method : {"arflow", "regennet"}) {
    SCOPED_TRACE(method);
    auto one = train(method + "1x16", "--method " + method);
    ASSERT_EQ(one.code, 0) << one.output;
    auto two = train(method + "2x8", "--method " + method + " --nproc 2");
    ASSERT_EQ(two.code, 0) << two.output;
    EXPECT_NE(two.output.find("data parallel over 2 processes (gloo): global batch 16 = 2 x 8"), std::string::npos)
        << two.output;
    EXPECT_EQ(count_of(two.output, "arflow: training"), 1) << "rank 1 prints nothing: " << two.output;
    // The same job started as torchrun or srun would: two processes, RANK / WORLD_SIZE / MASTER_PORT
    // in their environment, rank 0 hosting the store.
    const std::string job = std::string(ARFLOW_BINARY) + " train --data " + path("d/synth_train.h5") + " --config " +
                            path("tiny0.json") + " --method " + method + " --out " + path(method + "torchrun") +
                            device();
    // OMP_NUM_THREADS=1 as torchrun sets it: two processes of two threads each on two cores drift
    // further (1.1e-5 measured on an EPYC) than the thread counts of the other runs.
    const std::string env =
        "OMP_NUM_THREADS=1 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=" + std::to_string(free_port());
    auto torchrun = run_shell("RANK=1 " + env + " " + job + " > /dev/null 2>&1 & RANK=0 " + env + " " + job +
                              "; r=$?; wait $!; exit $((r + $?))");
    ASSERT_EQ(torchrun.code, 0) << torchrun.output;
    EXPECT_LT(weights_diff(path(method + "1x16"), path(method + "torchrun")), 1e-5);
    auto half = train(method + "1x8", "--method " + method + " --batch 8");
    ASSERT_EQ(half.code, 0) << half.output;
    EXPECT_LT(weights_diff(path(method + "1x16"), path(method + "2x8")), 1e-5);
    EXPECT_GT(weights_diff(path(method + "1x16"), path(method + "1x8")), 1e-4);  // the tolerance tells batches apart
    // The logged loss is the global batch's.
    auto last = [](const std::string& dir) {
      std::ifstream log(dir + "/log.jsonl");
      std::string line, previous;
      while (std::getline(log, line)) previous = line;
      return nlohmann::json::parse(previous)["loss"].get<double>();
    };
    EXPECT_NEAR(last(path(method + "1x16")), last(path(method + "2x8")), 1e-4);
  }
}

TEST_F(DataParallel, ResumesWithAnotherProcessCount) {
  ASSERT_EQ(train("whole", "").code, 0);
  for (const auto& [first, then] : {std::pair<std::string, std::string>{"--nproc 2", ""}, {"", "--nproc 2"}}) {
    const std::string out = "resumed" + std::to_string(first.size());
    auto a = train(out, "--steps 10 " + first);
    ASSERT_EQ(a.code, 0) << a.output;
    auto b = train(out, "--resume --steps 20 " + then);  // without --steps: the run's own 10
    ASSERT_EQ(b.code, 0) << b.output;
    EXPECT_LT(weights_diff(path("whole"), path(out)), 1e-5) << first << " then " << then;
    std::ifstream log(path(out) + "/log.jsonl");
    std::vector<int> steps;
    for (std::string line; std::getline(log, line);) steps.push_back(nlohmann::json::parse(line)["step"].get<int>());
    EXPECT_EQ(steps, (std::vector<int>{5, 10, 15, 20}));  // the curve continues
  }
}

namespace {

// The workers' pids from the launcher's first line ("rank 0 pid A, rank 1 pid B").
std::vector<pid_t> worker_pids(const std::string& log) {
  std::vector<pid_t> pids;
  const std::string text = read_file_bytes(log);
  const std::regex pattern("rank (\\d) pid (\\d+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it)
    pids.push_back(std::stoi((*it)[2]));
  return pids;
}
}  // namespace

TEST_F(DataParallel, AKilledWorkerStopsTheOthersAndTheCheckpointSurvives) {
  const std::string log = path("killed.log");
  const pid_t launcher =
      spawn("train --data " + path("d/synth_train.h5") + " --config " + path("tiny0.json") + " --out " +
                path("killed") + " --steps 1000000 --save-every 5 --nproc 2 --dist-timeout 20",
            log);
  ASSERT_TRUE(wait_for_file(path("killed/model.pt"), 120)) << read_file_bytes(log);
  const auto pids = worker_pids(log);
  ASSERT_EQ(pids.size(), 2u) << read_file_bytes(log);
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(pids[1], SIGKILL), 0);
  const int code = wait_for_exit(launcher, 60);
  ASSERT_NE(code, -1) << "the job hangs: " << read_file_bytes(log);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_LT(seconds, 25);  // within the grace period and the store timeout, not a hang
  EXPECT_NE(code, 0);
  const std::string output = read_file_bytes(log);
  EXPECT_EQ(count_of(output, "error:"), 1) << output;
  EXPECT_NE(output.find("worker rank 1 (pid " + std::to_string(pids[1]) + ") was killed by SIGKILL"), std::string::npos)
      << output;
  EXPECT_NE(kill(pids[0], 0), 0) << "rank 0 still runs";
  EXPECT_FALSE(trained_weights(path("killed")).empty());  // the last checkpoint loads
  auto resumed = train("killed", "--resume --steps 1");   // the binary reads it too (and has nothing to do)
  EXPECT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("nothing to do"), std::string::npos) << resumed.output;
}

TEST_F(DataParallel, CtrlCSavesAndTheRunResumes) {
  const std::string log = path("ctrlc.log");
  const pid_t launcher = spawn("train --data " + path("d/synth_train.h5") + " --config " + path("tiny0.json") +
                                   " --out " + path("ctrlc") + " --steps 1000000 --save-every 100000 --nproc 2",
                               log);
  ASSERT_TRUE(wait_for_file(path("ctrlc/log.jsonl"), 120)) << read_file_bytes(log);  // training has begun
  const auto pids = worker_pids(log);
  ASSERT_EQ(pids.size(), 2u) << read_file_bytes(log);
  ASSERT_EQ(kill(launcher, SIGINT), 0);  // as Ctrl-C in its terminal
  EXPECT_EQ(wait_for_exit(launcher, 60), 130) << read_file_bytes(log);
  const std::string output = read_file_bytes(log);
  EXPECT_EQ(count_of(output, "arflow: interrupted at step"), 1) << output;
  EXPECT_EQ(count_of(output, "error:"), 0) << output;
  EXPECT_FALSE(trained_weights(path("ctrlc")).empty());
}

TEST_F(DataParallel, BadLaunchesAreRefusedWithOneLine) {
  const std::string args =
      "train --data " + path("d/synth_train.h5") + " --config " + path("tiny0.json") + " --out " + path("bad");
  const std::string binary = ARFLOW_BINARY;
  auto expect_refused = [&](const std::string& env, const std::string& more, const std::string& message) {
    auto r = run_shell(env + " " + binary + " " + args + " " + more);
    EXPECT_EQ(r.code, 2) << env << " " << more << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("WARNING"), std::string::npos) << "c10d's own log lines: " << r.output;
  };
  expect_refused("WORLD_SIZE=2", "", "WORLD_SIZE: is 2 but RANK is not set");
  expect_refused("RANK=2 WORLD_SIZE=2", "", "RANK: 2 is outside 0..1");
  expect_refused("RANK=0", "", "RANK: is set but WORLD_SIZE is not");
  expect_refused("RANK=0 WORLD_SIZE=2", "--nproc 2", "--nproc: cannot start workers from a worker");
  expect_refused("", "--nproc 2 --batch 15", "cannot be split evenly over 2 processes");
  // A port in use, by the launcher and by a rank 0 that hosts the store itself.
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  listen(fd, 1);
  socklen_t size = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  const std::string port = std::to_string(ntohs(address.sin_port));
  expect_refused("MASTER_PORT=" + port, "--nproc 2", "the port is in use");
  expect_refused("RANK=0 WORLD_SIZE=2 MASTER_PORT=" + port, "", "the port is in use");
  close(fd);
  // A peer that never arrives: a timeout with the rendezvous named, not a hang.
  const auto start = std::chrono::steady_clock::now();
  expect_refused("RANK=1 WORLD_SIZE=2 MASTER_PORT=" + std::to_string(free_port()), "--dist-timeout 2",
                 "rendezvous at 127.0.0.1:");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30);
  EXPECT_FALSE(std::filesystem::exists(path("bad/model.pt")));
}

TEST_F(DataParallel, TheRecognizerTrainsOnTwoProcesses) {
  auto r = run("recognizer train --data " + path("d/synth_train.h5") + " --test " + path("d/synth_test.h5") +
               " --out " + path("rec") + " --config tiny --steps 6 --batch 8 --nproc 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(count_of(r.output, "accuracy on"), 1) << "rank 0 alone evaluates: " << r.output;
  EXPECT_NE(r.output.find("data parallel over 2 processes"), std::string::npos) << r.output;
}

TEST_F(DataParallel, ARunKilledAtRandomMomentsResumesToTheUninterruptedWeights) {
  // One process, dropout on (the tiny preset): kill -9 at several moments, each time --resume from
  // whatever checkpoint is there (or start again if none is yet), then finish.
  const std::string common =
      "train --data " + path("d/synth_train.h5") + " --config tiny --steps 200 --save-every 5 --out ";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run(common + path("uninterrupted")).code, 0);
  // Kill moments as shares of the uninterrupted run's time, so that a faster machine still kills
  // runs before they end (fixed moments of 0.3-1.8 s in a 40-step run killed one run of four on a
  // fast day). At 0.2-0.4 of it each run is killed with most of its steps left, after its start.
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> moment(0.2 * whole, 0.4 * whole);  // seconds after the start
  int killed = 0, killed_resumed = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const bool resume = std::filesystem::exists(path("killed9/model.pt"));
    const pid_t pid = spawn(common + path("killed9") + (resume ? " --resume" : ""), path("killed9.log"));
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng)));
    kill(pid, SIGKILL);
    const int code = wait_for_exit(pid, 60);
    if (code == 128 + SIGKILL) {
      ++killed;
      killed_resumed += resume;
    } else {
      EXPECT_EQ(code, 0) << read_file_bytes(path("killed9.log"));
    }
  }
  EXPECT_GE(killed, 2) << "the runs ended before the kills: nothing was tested";
  EXPECT_GE(killed_resumed, 1) << "no resumed run was killed: the resume of a killed resume was not tested";
  auto last = run(common + path("killed9") + (std::filesystem::exists(path("killed9/model.pt")) ? " --resume" : ""));
  ASSERT_EQ(last.code, 0) << last.output;
  EXPECT_EQ(weights_diff(path("uninterrupted"), path("killed9")), 0.0);
  for (const auto& entry : std::filesystem::directory_iterator(path("killed9")))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << "left behind: " << entry.path();
  std::ifstream log(path("killed9") + "/log.jsonl");  // every step logged once, in order
  std::vector<int> steps;
  for (std::string line; std::getline(log, line);) steps.push_back(nlohmann::json::parse(line)["step"].get<int>());
  std::vector<int> every_fifth;
  for (int step = 5; step <= 200; step += 5) every_fifth.push_back(step);
  EXPECT_EQ(steps, every_fifth);
}

TEST(KilledWriters, TheirTemporariesAreRemovedAndLiveWritersAreLeftAlone) {
  TempDir dir;
  const pid_t dead = fork();  // a pid that ran and is gone
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const std::string dead_temp = dir / ("model.pt.tmp-" + std::to_string(dead));
  const std::string live_temp = dir / ("model.pt.tmp-" + std::to_string(getppid()));  // the shell that runs us
  const std::string own_temp = dir / ("log.jsonl.tmp-" + std::to_string(getpid()));
  for (const auto& p : {dead_temp, live_temp, own_temp, dir / "model.pt", dir / "notes.tmp-x1"})
    write_file_atomic(p, "bytes");
  EXPECT_EQ(remove_stale_temporaries(dir.path().string()), 1);
  EXPECT_FALSE(std::filesystem::exists(dead_temp));
  for (const auto& p : {live_temp, own_temp, dir / "model.pt", dir / "notes.tmp-x1"})
    EXPECT_TRUE(std::filesystem::exists(p)) << p;
}

// ---------------------------------------------------------------- the --nproc launcher, in-process

// The workers of the launcher test below: this test binary run again by launch_workers with this
// test's filter. In a normal run (no RANK, no ARFLOW_TEST_LAUNCHER) it does nothing.
TEST(Launcher, WorkerBody) {
  const char* rank = std::getenv("RANK");
  const char* mode = std::getenv("ARFLOW_TEST_LAUNCHER");
  if (!rank || !mode) return;
  if (std::string(mode) == "sleep") {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    std::_Exit(0);
  }
  if (std::string(rank) == "1") {  // fails once rank 0 has started its child
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    std::_Exit(5);  // not kPeerLostExit (3), which the launcher reads as a consequence
  }
  const pid_t child = fork();  // something rank 0 started: a grandchild of the launcher
  if (child == 0) {
    execl("/bin/sleep", "sleep", "60", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::ofstream(std::getenv("ARFLOW_TEST_LAUNCHER_PID")) << child << "\n";
  std::this_thread::sleep_for(std::chrono::seconds(60));
  std::_Exit(0);
}

// The launcher reaped any child of its process (waitpid(-1)), so a caller's own child could vanish;
// and it signalled its workers alone, so what a worker had started outlived it. Both are fixed:
// it reaps only its workers and signals each worker's process group.
TEST(Launcher, ReapsOnlyItsWorkersAndStopsWhatTheyStarted) {
  TempDir dir;
  const std::vector<std::string> worker = {"test_distributed", "--gtest_filter=Launcher.WorkerBody"};
  DistributedOptions options;
  options.timeout_s = 5;
  const pid_t own = fork();  // the caller's child, ending while the launcher waits for its worker
  if (own == 0) {
    usleep(200000);
    _exit(7);
  }
  setenv("ARFLOW_TEST_LAUNCHER", "sleep", 1);
  EXPECT_EQ(cli::launch_workers(1, worker, options), 0);
  int status = 0;
  EXPECT_EQ(waitpid(own, &status, 0), own) << "the launcher reaped a child that is not its worker";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 7);

  const std::string pid_file = dir / "grandchild.pid";
  setenv("ARFLOW_TEST_LAUNCHER", "group", 1);
  setenv("ARFLOW_TEST_LAUNCHER_PID", pid_file.c_str(), 1);
  EXPECT_EQ(cli::launch_workers(2, worker, options), 5);  // rank 1 fails: rank 0 is stopped
  unsetenv("ARFLOW_TEST_LAUNCHER");
  unsetenv("ARFLOW_TEST_LAUNCHER_PID");
  pid_t grandchild = 0;
  std::ifstream(pid_file) >> grandchild;
  ASSERT_GT(grandchild, 0) << "rank 0 did not start its child";
  auto gone = [&] {  // no such process, or a zombie waiting for init
    if (kill(grandchild, 0) != 0) return true;
    std::ifstream stat("/proc/" + std::to_string(grandchild) + "/stat");
    std::string pid, name, state;
    stat >> pid >> name >> state;
    return state == "Z";
  };
  for (int i = 0; i < 100 && !gone(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const bool stopped = gone();
  if (!stopped) kill(grandchild, SIGKILL);
  EXPECT_TRUE(stopped) << "rank 0's child outlived it: the launcher signals workers, not their process groups";
}
