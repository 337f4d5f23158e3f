#pragma once

// Private (not installed: *_impl.h): the JSON objects of the port log's gripper fields, shared by
// the writer (PortRecorder), the reader (port_log.cc) and RecordedCell's field diff, so the
// field names live in one place. Public headers stay free of nlohmann.
#include <nlohmann/json.hpp>

#include "tracepick/plants/plant_ports.h"

namespace tracepick::hardware::internal {

nlohmann::json GripperStateToJson(const plants::GripperState& g);
nlohmann::json GripperCommandToJson(const plants::GripperCommand& c);

}  // namespace tracepick::hardware::internal
