#pragma once
// The compute thread of the reaction service: frames of many sessions come in from the network
// thread; whatever is waiting when the thread is free goes through Reactor::push_batch together,
// one batch per group of sessions that can share one (Reactor::batches_with).
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <torch/torch.h>

#include "arflow/stream.h"

namespace arflow {

class Batcher {
 public:
  // Called on the compute thread: the reaction [56,3], or an undefined tensor and the error.
  using Done = std::function<void(torch::Tensor reaction, std::string error)>;
  Batcher();
  ~Batcher();  // stop()
  // frame: [56,3] axis-angle, finite (f32_frame / parse_json_frame). A session has at most one
  // frame waiting at a time in each batch; a second waits for the next batch, in order.
  void submit(std::shared_ptr<Reactor> session, torch::Tensor frame, Done done);
  void stop();  // ends the thread after the batch it is running; later frames are dropped
  int64_t batches() const;
  int64_t frames() const;
  double busy_seconds() const;  // spent computing batches

 private:
  struct Job {
    std::shared_ptr<Reactor> session;
    torch::Tensor frame;
    Done done;
    torch::Tensor reaction;  // [56,3], or undefined and `error`, once the job has run
    std::string error;
  };
  void loop();
  // The waiting jobs that run now: the first of each session's, the rest stay in `waiting_`.
  std::vector<Job> take_batch();
  // Fill each job's reaction or error; loop() calls the Dones once the counters include them,
  // so a client that has its reply sees it in /health.
  static void run_group(std::vector<Job>& group);  // one push_batch; one push each if it fails
  static void run_alone(Job& job);                 // one push; its error to the job

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Job> waiting_;
  bool stopping_ = false;
  int64_t batches_ = 0, frames_ = 0;
  double busy_s_ = 0;
  std::thread thread_;
};

}  // namespace arflow
