// Bullet plant benchmarks: one physics step of the full cell (UR10 + gripper + bin + N settled
// parts from the default catalogue), one plant control period (servo + 2 physics steps), and one
// settled bin scene (GenerateBinScene). real_time_factor = simulated seconds per wall-clock second.
#include <map>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "tracepick/plants/bullet/bullet_plant.h"
#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/systems/framework/context.h"

namespace {

using namespace tracepick;

// Settled scenes are generated once per part count (the drop takes seconds).
const bullet::Scene& SettledScene(int num_parts) {
  static std::map<int, bullet::Scene> scenes;
  auto it = scenes.find(num_parts);
  if (it == scenes.end()) {
    bullet::BinSceneOptions options;
    options.num_parts = num_parts;
    options.seed = 7;
    it = scenes.emplace(num_parts, bullet::GenerateBinScene(parts::PartCatalogue::LoadDefault(), options)).first;
  }
  return it->second;
}

// range(1) = 0: measured right after the scene was loaded (0.2 s), its parts asleep as the scene
// generator leaves a settled bin; 1: after 3 s more (as in a plant that has run a while);
// 2: every part woken (PartInstance::asleep = false, measured 0.2 s after loading), as while
// the arm works in the pile.
void BM_PhysicsStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<bullet::PartInstance> parts = SettledScene(n).parts;
  if (state.range(1) == 2) {
    for (bullet::PartInstance& p : parts) p.asleep = false;
  }
  bullet::CellWorld world({}, parts);
  const int warm = state.range(1) == 1 ? 1500 : 100;
  for (int i = 0; i < warm; ++i) world.StepControlPeriod();  // the servo targets stay set
  int sleeping = 0;
  for (int i = 0; i < n; ++i) sleeping += world.IsPartAsleep(i);
  state.counters["sleeping_parts"] = sleeping;
  for (auto _ : state) world.StepPhysics();
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * world.config().time_step, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStep)
    ->Args({0, 0})
    ->Args({5, 0})
    ->Args({20, 0})
    ->Args({20, 1})
    ->Args({20, 2})
    ->Unit(benchmark::kMicrosecond);

void BM_PlantControlPeriod(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  bullet::SimCameraOptions camera;
  camera.noise.enabled = false;
  const bullet::BulletPlant plant({}, SettledScene(n), camera);
  auto context = plant.CreateDefaultContext();
  plant.GetInputPort(plants::port_names::kJointPositionCommand).FixValue(context.get(), Eigen::VectorXd(plant.config().initial_q));
  plant.GetInputPort(plants::port_names::kGripperCommand).FixValue(context.get(), plants::GripperCommand{});
  const systems::Event& update = plant.events().front();
  systems::DiscreteValues next = context->get_state().discrete;
  for (auto _ : state) {
    const systems::EventStatus status = plant.RunDiscreteUpdate(update, *context, &next);
    if (!status.succeeded()) state.SkipWithError(status.message().c_str());
    context->SetDiscreteState(0, next.value(0));
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * plant.config().servo.control_period, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantControlPeriod)->Arg(20)->Unit(benchmark::kMicrosecond);

// One settled 6-part bin from the default catalogue (a new seed each iteration), the size
// `tracepick simulate` settles per trial (it starts the robot at its place pose instead of the
// default initial_q): drops, settling, waiting for sleep.
void BM_GenerateBinScene(benchmark::State& state) {
  const auto catalogue = parts::PartCatalogue::LoadDefault();
  bullet::BinSceneOptions options;
  options.num_parts = static_cast<int>(state.range(0));
  int asleep = 0, parts = 0;
  for (auto _ : state) {
    ++options.seed;
    const bullet::Scene scene = bullet::GenerateBinScene(catalogue, options);
    for (const bullet::PartInstance& p : scene.parts) asleep += p.asleep;
    parts += static_cast<int>(scene.parts.size());
  }
  state.counters["asleep_fraction"] = parts > 0 ? static_cast<double>(asleep) / parts : 0.0;
}
BENCHMARK(BM_GenerateBinScene)->Arg(6)->Iterations(12)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
