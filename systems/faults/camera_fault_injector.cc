#include "tracepick/systems/faults/camera_fault_injector.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "tracepick/common/random_generator.h"

namespace tracepick::faults {
namespace {

void RequireProbability(const char* field, double p) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument(std::string("CameraFaultConfig: ") + field + " must be in [0, 1], got " +
                                std::to_string(p));
  }
}

std::uint64_t TimestampKey(double timestamp) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &timestamp, sizeof(bits));
  return bits;
}

}  // namespace

void CameraFaultConfig::Validate() const {
  RequireProbability("drop_probability", drop_probability);
  RequireProbability("holes_probability", holes_probability);
  if (holes_per_frame < 0) throw std::invalid_argument("CameraFaultConfig: holes_per_frame must be >= 0");
  if (!(hole_radius_px > 0.0) || !std::isfinite(hole_radius_px)) {
    throw std::invalid_argument("CameraFaultConfig: hole_radius_px must be positive and finite");
  }
}

CameraFaultInjector::CameraFaultInjector(CameraFaultConfig config, std::uint64_t default_seed)
    : config_(config), default_seed_(default_seed) {
  config_.Validate();
  DeclareAbstractInputPort(plants::port_names::kCameraFrame, plants::CameraFrame{});
  DeclareAbstractState(std::uint64_t{default_seed});
  DeclareAbstractOutputPort(plants::port_names::kCameraFrame, &CameraFaultInjector::CalcFrame);
}

void CameraFaultInjector::SetDefaultState(const systems::Context&, systems::State* state) const {
  state->get_mutable_abstract_value<std::uint64_t>(0) = default_seed_;
}

void CameraFaultInjector::SetRandomState(const systems::Context&, systems::State* state,
                                         RandomGenerator* generator) const {
  state->get_mutable_abstract_value<std::uint64_t>(0) = (*generator)();
}

void CameraFaultInjector::CalcFrame(const systems::Context& context, plants::CameraFrame* frame) const {
  const auto& in = get_input_port(0).Eval<plants::CameraFrame>(context);
  RandomGenerator rng(DeriveSeed(context.get_abstract_state<std::uint64_t>(0), TimestampKey(in.timestamp)));
  const bool drop = rng.Uniform() < config_.drop_probability;
  const bool holes = rng.Uniform() < config_.holes_probability;
  if (drop) {
    frame->depth = perception::DepthImage(1, 1);
    frame->intrinsics = in.intrinsics;
    frame->X_RC = in.X_RC;
    frame->timestamp = in.timestamp;
    frame->color.reset();
    frame->cheat_part_ids.reset();
    return;
  }
  *frame = in;
  if (!holes) return;
  perception::DepthImage& depth = frame->depth;
  const double r = config_.hole_radius_px;
  for (int k = 0; k < config_.holes_per_frame; ++k) {
    const double cu = rng.Uniform() * depth.width();
    const double cv = rng.Uniform() * depth.height();
    for (int v = std::max(0, static_cast<int>(cv - r)); v <= std::min(depth.height() - 1, static_cast<int>(cv + r)); ++v) {
      for (int u = std::max(0, static_cast<int>(cu - r)); u <= std::min(depth.width() - 1, static_cast<int>(cu + r)); ++u) {
        if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= r * r) depth.set(u, v, 0.0f);
      }
    }
  }
}

}  // namespace tracepick::faults
