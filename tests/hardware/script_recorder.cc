#include "script_recorder.h"

#include <chrono>

namespace tracepick::hardware::testing {

ScriptRecorder::ScriptRecorder() : listener_(0) { thread_ = std::thread([this] { Run(); }); }

ScriptRecorder::~ScriptRecorder() {
  stop_ = true;
  thread_.join();
}

void ScriptRecorder::Run() {
  while (!stop_) {
    TcpConnection c;
    try {
      c = listener_.Accept(0.05);
    } catch (const TcpError&) {
      continue;
    }
    char buffer[4096];
    while (!stop_) {
      std::size_t n = 0;
      try {
        n = c.Receive(buffer, sizeof buffer, 0.02);
      } catch (const TcpError&) {
        break;  // client closed; wait for the next one
      }
      if (n > 0) {
        std::lock_guard<std::mutex> lock(mutex_);
        text_.append(buffer, n);
        chunks_.emplace_back(std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(),
                             text_.size());
        cv_.notify_all();
      }
    }
  }
}

std::string ScriptRecorder::text() {
  std::lock_guard<std::mutex> lock(mutex_);
  return text_;
}

int ScriptRecorder::Count(const std::string& needle) {
  std::lock_guard<std::mutex> lock(mutex_);
  int n = 0;
  for (std::size_t p = text_.find(needle); p != std::string::npos; p = text_.find(needle, p + 1)) ++n;
  return n;
}

bool ScriptRecorder::WaitFor(const std::string& needle, int count, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (Count(needle) >= count) return true;
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::milliseconds(10));
  }
  return Count(needle) >= count;
}

}  // namespace tracepick::hardware::testing

namespace tracepick::hardware::testing {
double ScriptRecorder::FirstArrival(const std::string& needle) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t p = text_.find(needle);
  if (p == std::string::npos) return -1;
  for (const auto& [t, end] : chunks_)
    if (end >= p + needle.size()) return t;
  return -1;
}
}  // namespace tracepick::hardware::testing
