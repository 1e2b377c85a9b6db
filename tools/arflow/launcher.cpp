// The --nproc launcher (launcher.h): N worker processes of this binary on one machine, supervised.
#include "launcher.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <thread>

#include "arflow/errors.h"

extern char** environ;

namespace arflow::cli {

namespace {

// A variable set to something in this environment (torchrun's convention: empty is unset).
bool in_environment(const char* name) {
  const char* value = std::getenv(name);
  return value && *value;
}

std::atomic<int> g_launcher_signals{0};
void count_signal(int) { g_launcher_signals.fetch_add(1); }

std::string signal_name(int sig) {
  const char* name = sigabbrev_np(sig);
  return name ? std::string("SIG") + name : "signal " + std::to_string(sig);
}

// KEY=VALUE strings for execve: this environment without the keys we set, then ours.
std::vector<std::string> worker_environment(const std::vector<std::pair<std::string, std::string>>& ours) {
  std::vector<std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string entry(*e);
    bool replaced = false;
    for (const auto& [key, value] : ours) replaced |= entry.rfind(key + "=", 0) == 0;
    if (!replaced) out.push_back(entry);
  }
  for (const auto& [key, value] : ours) out.push_back(key + "=" + value);
  return out;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Starts one worker: this binary (exe) with `arguments`, in this environment with `ours` set, in
// its own process group (Ctrl-C reaches it through the launcher, once), stopped when the launcher
// dies. Returns its pid.
pid_t start_worker(const std::string& exe, std::vector<std::string> arguments,
                   const std::vector<std::pair<std::string, std::string>>& ours, pid_t launcher) {
  std::vector<std::string> environment = worker_environment(ours);
  auto envp = c_strings(environment), args = c_strings(arguments);
  const pid_t pid = fork();
  if (pid < 0) fail("--nproc", std::string("cannot start a worker (") + std::strerror(errno) + ")");
  if (pid == 0) {  // the worker
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // the launcher killed: stop (rank 0 saves)
    if (getppid() != launcher) _exit(kPeerLostExit);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execve(exe.c_str(), args.data(), envp.data());
    _exit(127);
  }
  setpgid(pid, pid);  // here too: the group exists before the launcher may signal it
  return pid;
}

// The one line on stderr about the worker whose failure stopped the job (its exit code, or the
// signal that killed it); returns the launcher's exit code.
int report_failure(int rank, pid_t pid, int code, int signal_number) {
  const std::string who = "worker rank " + std::to_string(rank) + " (pid " + std::to_string(pid) + ")";
  if (signal_number)
    std::cerr << "arflow: error: " << who << " was killed by " << signal_name(signal_number)
              << "; stopped the other workers. "
              << "The last checkpoint is intact: continue with --resume\n";
  else if (code == kPeerLostExit)
    std::cerr << "arflow: error: " << who
              << " lost contact with its peers (one hung or took longer than --dist-timeout); "
              << "stopped the other workers\n";
  else
    std::cerr << "arflow: error: " << who << " failed (exit " << code << "); stopped the other workers\n";
  return signal_number ? 1 : code;
}

}  // namespace

int launch_workers(int nproc, const std::vector<std::string>& arguments, const DistributedOptions& options) {
  if (nproc < 1 || nproc > 1024) fail("--nproc", "must be in 1..1024");
  if (options.world_size > 1 || in_environment("RANK"))
    fail("--nproc",
         "cannot start workers from a worker (RANK / WORLD_SIZE are set): give either --nproc or the torchrun "
         "environment");
  const RendezvousHost store(options);  // lives until every worker has ended
  const int port = store.port();
  std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string threads = std::to_string(std::max(1, cores / nproc));

  struct sigaction action {
  }, old_int{}, old_term{};
  action.sa_handler = count_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);
  const pid_t launcher = getpid();
  std::vector<pid_t> pids(nproc, -1);
  std::vector<bool> running(nproc, false);
  for (int r = 0; r < nproc; ++r) {
    std::vector<std::pair<std::string, std::string>> ours = {
        {"RANK", std::to_string(r)},  {"LOCAL_RANK", std::to_string(r)},     {"WORLD_SIZE", std::to_string(nproc)},
        {"MASTER_ADDR", "127.0.0.1"}, {"MASTER_PORT", std::to_string(port)}, {"ARFLOW_AGENT_STORE", "1"},
        {"ARFLOW_LAUNCHED", "1"}};
    if (!in_environment("OMP_NUM_THREADS"))
      ours.push_back({"OMP_NUM_THREADS", threads});  // cores shared, not oversubscribed
    pids[r] = start_worker(exe, arguments, ours, launcher);
    running[r] = true;
  }
  std::cerr << "arflow: --nproc " << nproc << ": workers";
  for (int r = 0; r < nproc; ++r) std::cerr << (r ? ", " : " ") << "rank " << r << " pid " << pids[r];
  std::cerr << " (" << threads << " thread" << (threads == "1" ? "" : "s") << " each); rendezvous 127.0.0.1:" << port
            << "\n";

  using Clock = std::chrono::steady_clock;
  int alive = nproc, forwarded = 0, failed_rank = -1, failed_code = 0, failed_signal = 0;
  bool sent_kill = false, saving_after_ctrl_c = false, killed_after_ctrl_c = false;
  Clock::time_point kill_at = Clock::time_point::max();
  const auto grace = std::chrono::milliseconds(static_cast<int64_t>(std::min(options.timeout_s, 10.0) * 1000));
  // After Ctrl-C, how long the others have to finish their step and save (a hung one is killed).
  const auto save_deadline = grace + std::chrono::milliseconds(static_cast<int64_t>(options.timeout_s * 1000));
  // Each worker leads its own process group (setpgid in the child, and here, whichever runs first):
  // a signal goes to the group, so whatever a worker started stops with it.
  auto signal_all = [&](int sig) {
    for (int r = 0; r < nproc; ++r)
      if (running[r] && kill(-pids[r], sig) != 0) kill(pids[r], sig);
  };
  // Reaps our own workers only: waitpid(-1) would also reap children that the process (a Python
  // host, a test harness) started itself and waits for.
  auto reap_one = [&](int& status) -> pid_t {
    for (int r = 0; r < nproc; ++r)
      if (running[r]) {
        const pid_t pid = waitpid(pids[r], &status, WNOHANG);
        if (pid > 0) return pid;
      }
    return 0;
  };
  while (alive > 0) {
    int status = 0;
    const pid_t pid = reap_one(status);
    if (pid > 0) {
      const int r = static_cast<int>(std::find(pids.begin(), pids.end(), pid) - pids.begin());
      if (r >= nproc) continue;
      running[r] = false;
      --alive;
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      // The cause, not a consequence: a peer's death before the "lost contact" of the others it caused.
      const bool worse = failed_rank < 0 || (failed_code == kPeerLostExit && code != kPeerLostExit && !sent_kill);
      if (code != 0 && worse) {
        failed_rank = r;
        failed_code = code;
        failed_signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      }
      // Ctrl-C reached every worker, and each stops after the step they finish together; rank 0 may
      // still be saving when the others have gone, and a SIGTERM now would be its second signal (it
      // would leave at once, unsaved). Any other failure stops the others: they save nothing half-done.
      const bool stopping_for_ctrl_c = code == 130 && forwarded > 0;
      if (code != 0 && kill_at == Clock::time_point::max()) {
        if (!stopping_for_ctrl_c) signal_all(SIGTERM);
        saving_after_ctrl_c = stopping_for_ctrl_c;
        kill_at = Clock::now() + (stopping_for_ctrl_c ? save_deadline : grace);
      }
      continue;
    }
    while (forwarded < g_launcher_signals.load()) {  // Ctrl-C: once to let rank 0 save, twice to stop now
      signal_all(SIGINT);
      ++forwarded;
    }
    if (Clock::now() >= kill_at) {
      for (int r = 0; saving_after_ctrl_c && r < nproc; ++r)  // what was lost, said once per worker
        if (running[r]) {
          std::cerr << "arflow: error: worker rank " << r << " (pid " << pids[r] << ") had not stopped "
                    << std::chrono::duration_cast<std::chrono::seconds>(save_deadline).count()
                    << " s after Ctrl-C and was killed" << (r == 0 ? " before it saved this step" : "")
                    << "; any checkpoint written before is intact (continue with --resume)\n";
          killed_after_ctrl_c = true;
        }
      signal_all(SIGKILL);
      sent_kill = true;
      kill_at = Clock::time_point::max() - std::chrono::hours(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (failed_rank < 0) return 0;
  if (failed_code == 130 && forwarded > 0) return killed_after_ctrl_c ? 1 : 130;  // interrupted: rank 0 said where
  return report_failure(failed_rank, pids[failed_rank], failed_code, failed_signal);
}

}  // namespace arflow::cli
