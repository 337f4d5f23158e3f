#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tracepick/plants/hardware/tcp_socket.h"

namespace tracepick::hardware::testing {

/// A loopback stand-in for the UR secondary interface (port 30002): accepts clients one after
/// another and records every byte they send (URScript programs).
class ScriptRecorder {
 public:
  ScriptRecorder();
  ~ScriptRecorder();
  int port() const { return listener_.port(); }
  std::string text();
  /// Waits until the recorded text contains `needle` `count` times; returns whether it did.
  bool WaitFor(const std::string& needle, int count = 1, double timeout_s = 5.0);
  int Count(const std::string& needle);
  /// Steady-clock time (s) at which the bytes holding the first `needle` arrived; < 0 if none.
  double FirstArrival(const std::string& needle);

 private:
  void Run();
  TcpListener listener_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::string text_;
  std::vector<std::pair<double, std::size_t>> chunks_;  // arrival time, text size after it
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace tracepick::hardware::testing
