#include "batcher.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "arflow/errors.h"

namespace arflow {

Batcher::Batcher() : thread_([this] { loop(); }) {}

Batcher::~Batcher() { stop(); }

void Batcher::submit(std::shared_ptr<Reactor> session, torch::Tensor frame, Done done) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    waiting_.push_back({std::move(session), std::move(frame), std::move(done), {}, {}});
  }
  wake_.notify_one();
}

void Batcher::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    waiting_.clear();
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

int64_t Batcher::batches() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return batches_;
}

double Batcher::busy_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busy_s_;
}

int64_t Batcher::frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_;
}

std::vector<Batcher::Job> Batcher::take_batch() {
  std::vector<Job> now, later;
  std::set<const Reactor*> taken;
  for (auto& job : waiting_) (taken.insert(job.session.get()).second ? now : later).push_back(std::move(job));
  waiting_ = std::move(later);
  return now;
}

void Batcher::run_alone(Job& job) {
  try {
    job.reaction = job.session->push(job.frame);
  } catch (const UserError& e) {
    job.error = e.what();  // "<field>: <detail>" where it names a field (errors.h)
  } catch (const std::exception& e) {
    job.error = std::string("internal error: ") + e.what();
  }
}

void Batcher::run_group(std::vector<Job>& group) {
  if (group.size() == 1) return run_alone(group[0]);
  std::vector<Reactor*> sessions;
  std::vector<torch::Tensor> frames;
  for (auto& job : group) {
    sessions.push_back(job.session.get());
    frames.push_back(job.frame);
  }
  torch::Tensor reactions;  // [S,56,3]
  try {
    reactions = Reactor::push_batch(sessions, torch::stack(frames));
  } catch (const std::exception&) {
    for (auto& job : group) run_alone(job);  // a failed batch changes no session: find the one that fails
    return;
  }
  for (size_t s = 0; s < group.size(); ++s) group[s].reaction = reactions[int64_t(s)];
}

void Batcher::loop() {
  torch::NoGradGuard no_grad;
  while (true) {
    std::vector<Job> jobs;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !waiting_.empty(); });
      if (stopping_) return;
      jobs = take_batch();
    }
    // Groups of sessions that can share a push_batch, in order of arrival.
    std::vector<std::vector<Job>> groups;
    for (auto& job : jobs) {
      auto group = std::find_if(groups.begin(), groups.end(),
                                [&](const auto& g) { return g[0].session->batches_with(*job.session); });
      if (group != groups.end())
        group->push_back(std::move(job));
      else
        groups.push_back({std::move(job)});
    }
    // Fairness: the cheapest groups (fewest Euler steps a frame) run first, and each group's
    // replies go out as soon as it is done. So a frame of a light session waits for at most the
    // batch already running when it came, then for no heavier group (docs/serving.md states the bound).
    std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
      return a[0].session->options().generate.steps < b[0].session->options().generate.steps;
    });
    for (auto& group : groups) {
      const auto start = std::chrono::steady_clock::now();
      run_group(group);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++batches_;
        frames_ += int64_t(group.size());
        busy_s_ += seconds;
      }
      for (auto& job : group) job.done(job.reaction, job.error);
    }
  }
}

}  // namespace arflow
