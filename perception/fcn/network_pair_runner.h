#pragma once

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "tracepick/perception/fcn/fcn_network.h"

namespace tracepick::perception {

/// Runs two networks on one input at the same time, each on its own persistent worker thread with
/// one libtorch (OpenMP) thread. On this 2-core machine that beats running them one after the
/// other with two threads each: a 67k-parameter FCN's 16-channel convolutions scale poorly over
/// threads (README "Performance": BM_FcnInfer/156/bf16:*/pair:1 against pair:0). The workers start
/// once (DESIGN.md: a thread per call costs 4x). Run is thread-safe; concurrent callers take
/// turns, so in a program that already runs one trial per core, run the networks sequentially
/// instead (the default, FcnPredictorConfig::parallel_networks).
class NetworkPairRunner {
 public:
  NetworkPairRunner();
  ~NetworkPairRunner();
  NetworkPairRunner(const NetworkPairRunner&) = delete;
  NetworkPairRunner& operator=(const NetworkPairRunner&) = delete;

  /// first->Forward(input) and second->Forward(input); either may be null (its result is empty).
  /// Rethrows the first network's exception, else the second's, after both have finished.
  void Run(const FcnNetwork* first, const FcnNetwork* second, const FloatImage& input,
           std::vector<FloatImage>* first_output, std::vector<FloatImage>* second_output);

 private:
  struct Job {
    const FcnNetwork* network{nullptr};
    std::vector<FloatImage>* output{nullptr};
    std::exception_ptr error;
    bool pending{false};
  };
  void Work(Job* job);

  std::mutex run_mutex_;  // one Run at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const FloatImage* input_{nullptr};
  Job jobs_[2];
  bool quit_{false};
  std::thread workers_[2];
};

}  // namespace tracepick::perception
