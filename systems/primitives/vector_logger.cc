#include "tracepick/systems/primitives/vector_logger.h"

#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {

VectorLogger::VectorLogger(int size) : VectorLogger(size, 0.0, true) {}

VectorLogger::VectorLogger(int size, double publish_period) : VectorLogger(size, publish_period, false) {}

VectorLogger::VectorLogger(int size, double publish_period, bool per_step)
    : size_(size), publish_period_(publish_period) {
  internal::CheckPositiveSize("VectorLogger", "size", size);
  if (!per_step) internal::CheckPeriod("VectorLogger", "the publish period", publish_period);
  DeclareVectorInputPort("u", size);
  // Never recomputed (no prerequisites): the calc leaves the value as the publishes wrote it.
  log_index_ = DeclareCacheEntry(
      "log", VectorLog(size), [](const Context&, VectorLog*) {}, {nothing_ticket()});
  if (per_step) {
    DeclarePerStepPublishEvent(&VectorLogger::Record);
  } else {
    DeclarePeriodicPublishEvent(publish_period, 0.0, &VectorLogger::Record);
  }
}

VectorLog& VectorLogger::MutableLog(const Context& context) const {
  return get_mutable_cache_value(context, log_index_).get_mutable_value<VectorLog>();
}

const VectorLog& VectorLogger::GetLog(const Context& logger_context) const { return MutableLog(logger_context); }

void VectorLogger::ClearLog(const Context& logger_context) const { MutableLog(logger_context).Clear(); }

void VectorLogger::Record(const Context& context) const {
  MutableLog(context).Append(context.get_time(), get_input_port(0).Eval(context));
}

}  // namespace tracepick::systems
