#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "tracepick/plants/hardware/gripper_interface.h"
#include "tracepick/plants/hardware/gripper_register_map.h"

namespace tracepick::hardware {

class GripperError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModbusGripperConfig {
  std::string host{"127.0.0.1"};
  int port{502};
  int slave_id{1};
  double timeout{0.1};  ///< s per Modbus request
  GripperRegisterMap map;
};

/// The modular gripper over Modbus TCP (libmodbus). Goals go to holding registers (one
/// write-multiple-registers request when the goal block is contiguous, so the gripper never sees
/// half a goal), then goal_sequence increments. Status is read in one request spanning the
/// status registers. Every failure, a timeout included, throws GripperError naming the
/// request and the registers.
class ModbusGripper final : public GripperInterface {
 public:
  explicit ModbusGripper(ModbusGripperConfig config);
  ~ModbusGripper() override;
  ModbusGripper(const ModbusGripper&) = delete;
  ModbusGripper& operator=(const ModbusGripper&) = delete;

  void Command(const plants::GripperCommand& command) override;
  plants::GripperState Poll() override;
  const ModbusGripperConfig& config() const { return config_; }

 private:
  [[noreturn]] void Fail(const std::string& what) const;
  ModbusGripperConfig config_;
  void* ctx_ = nullptr;  // modbus_t (kept out of the header)
  std::optional<plants::GripperCommand> last_;
  int sequence_ = 0;
  bool sealed_ = false;
};

}  // namespace tracepick::hardware
