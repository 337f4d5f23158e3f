// Watchdog reaction of the UR driver with the real clock, against the loopback peers of the
// tests (RTDE server + secondary-interface recorder): the time from the event to the arrival of
// the stopj program at the (fake) controller. The driver cycles on its own thread at 500 Hz.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <vector>
#include <chrono>
#include <thread>

#include "script_recorder.h"
#include "tracepick/plants/hardware/ur_robot_driver.h"
#include "ur_test_robot.h"

namespace {

using tracepick::hardware::SteadyClock;
using tracepick::hardware::UrDriverConfig;
using tracepick::hardware::UrRobotDriver;
using tracepick::hardware::testing::UrTestRobot;
using tracepick::plants::ArmVector;

double Now() { return SteadyClock()(); }

enum class Event { kConnectionDrop, kStateStops, kDiagramSilent };

// One trial: connect, stream for 20 cycles, cause `event`, return the reaction time (s).
double Trial(Event event) {
  UrTestRobot robot;
  UrDriverConfig config = robot.Config();
  config.state_wait = 0.0;  // background cycling: the thread paces itself
  config.command_timeout = event == Event::kDiagramSilent ? 0.02 : 10.0;
  auto sink = std::make_shared<tracepick::hardware::SecondaryInterface>("127.0.0.1", robot.secondary.port(), 2.0);
  auto driver = std::make_unique<UrRobotDriver>(config, sink, SteadyClock());
  std::thread connecting([&] { driver->Connect(); });
  while (!robot.rtde.started()) std::this_thread::sleep_for(std::chrono::microseconds(200));
  robot.SendState(ArmVector::Zero());
  connecting.join();
  driver->RunInBackground();
  std::atomic<bool> feed{true}, command{true};
  std::atomic<double> last_state{0.0};
  std::thread robot_side([&] {  // the controller's 500 Hz state stream
    auto next = std::chrono::steady_clock::now();
    while (feed) {
      try {
        robot.SendState(ArmVector::Zero());
        last_state = Now();
      } catch (...) {
        return;
      }
      next += std::chrono::microseconds(2000);
      std::this_thread::sleep_until(next);
    }
  });
  auto next = std::chrono::steady_clock::now();
  double last_command = 0;
  for (int k = 0; k < 20; ++k) {  // the diagram's commands
    driver->Command(ArmVector::Zero(), ArmVector::Zero());
    last_command = Now();
    next += std::chrono::microseconds(2000);
    std::this_thread::sleep_until(next);
  }
  double t0 = 0;
  std::thread diagram;
  switch (event) {
    case Event::kConnectionDrop:
      command = true;
      diagram = std::thread([&] {
        while (command) {
          driver->Command(ArmVector::Zero(), ArmVector::Zero());
          std::this_thread::sleep_for(std::chrono::microseconds(2000));
        }
      });
      feed = false;
      robot_side.join();
      t0 = Now();
      robot.rtde.Drop();
      break;
    case Event::kStateStops:
      diagram = std::thread([&] {
        while (command) {
          driver->Command(ArmVector::Zero(), ArmVector::Zero());
          std::this_thread::sleep_for(std::chrono::microseconds(2000));
        }
      });
      feed = false;
      robot_side.join();
      t0 = last_state;  // the last package the controller sent
      break;
    case Event::kDiagramSilent:
      t0 = last_command;
      break;
  }
  robot.secondary.WaitFor("def tracepick_stop()", 1, 2.0);
  const double t1 = robot.secondary.FirstArrival("def tracepick_stop()");
  command = false;
  if (diagram.joinable()) diagram.join();
  feed = false;
  if (robot_side.joinable()) robot_side.join();
  driver->StopBackground();
  return t1 < 0 ? 2.0 : t1 - t0;
}

// Time = from the event (the drop; the last state package; the last command) to the stop
// program's arrival. Counters: median and max over the trials, and the median beyond the
// configured watchdog threshold (what the detection and the stop path add).
void Run(benchmark::State& state, Event event, double threshold) {
  std::vector<double> r;
  for (auto _ : state) {
    r.push_back(Trial(event));
    state.SetIterationTime(r.back());
  }
  std::sort(r.begin(), r.end());
  const double median = r[r.size() / 2];
  state.counters["median_ms"] = median * 1e3;
  state.counters["max_ms"] = r.back() * 1e3;
  state.counters["median_beyond_threshold_ms"] = (median - threshold) * 1e3;
}

void BM_StopAfterConnectionDrop(benchmark::State& s) { Run(s, Event::kConnectionDrop, 0.0); }
void BM_StopAfterStateStops(benchmark::State& s) { Run(s, Event::kStateStops, 3 * 0.002); }
void BM_StopAfterDiagramSilence(benchmark::State& s) { Run(s, Event::kDiagramSilent, 0.02); }

BENCHMARK(BM_StopAfterConnectionDrop)->UseManualTime()->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StopAfterStateStops)->UseManualTime()->Iterations(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StopAfterDiagramSilence)->UseManualTime()->Iterations(30)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
