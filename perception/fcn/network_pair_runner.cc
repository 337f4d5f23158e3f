#include "tracepick/perception/fcn/network_pair_runner.h"

#include <omp.h>

#include <ATen/Parallel.h>

namespace tracepick::perception {

NetworkPairRunner::NetworkPairRunner() {
  workers_[0] = std::thread([this] { Work(&jobs_[0]); });
  try {
    workers_[1] = std::thread([this] { Work(&jobs_[1]); });
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    workers_[0].join();  // a joinable thread left behind would terminate the program
    throw;
  }
}

NetworkPairRunner::~NetworkPairRunner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void NetworkPairRunner::Work(Job* job) {
  // libtorch sets each new thread's OpenMP team size from its process-wide count on first use;
  // trigger that here, then make this thread's team one thread (only this thread's setting:
  // at::set_num_threads would change the count for every thread started later).
  at::get_num_threads();
  omp_set_num_threads(1);
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return quit_ || job->pending; });
    if (quit_) return;
    const FloatImage& input = *input_;
    lock.unlock();
    std::exception_ptr error;
    try {
      *job->output = job->network->Forward(input);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    job->error = error;
    job->pending = false;
    done_.notify_all();
  }
}

void NetworkPairRunner::Run(const FcnNetwork* first, const FcnNetwork* second, const FloatImage& input,
                            std::vector<FloatImage>* first_output, std::vector<FloatImage>* second_output) {
  std::lock_guard<std::mutex> run_lock(run_mutex_);
  first_output->clear();
  second_output->clear();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    input_ = &input;
    jobs_[0] = Job{first, first_output, nullptr, first != nullptr};
    jobs_[1] = Job{second, second_output, nullptr, second != nullptr};
  }
  wake_.notify_all();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return !jobs_[0].pending && !jobs_[1].pending; });
  for (const Job& job : jobs_) {
    if (job.error) std::rethrow_exception(job.error);
  }
}

}  // namespace tracepick::perception
