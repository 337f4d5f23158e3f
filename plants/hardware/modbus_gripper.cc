#include "tracepick/plants/hardware/modbus_gripper.h"

#include <modbus/modbus.h>

#include <algorithm>
#include <cerrno>
#include <vector>

namespace tracepick::hardware {
namespace {
modbus_t* Ctx(void* p) { return static_cast<modbus_t*>(p); }
}  // namespace

ModbusGripper::ModbusGripper(ModbusGripperConfig config) : config_(std::move(config)) {
  config_.map.Validate();
  if (!(config_.timeout > 0)) throw std::invalid_argument("ModbusGripper: timeout must be > 0");
  modbus_t* ctx = modbus_new_tcp(config_.host.c_str(), config_.port);
  if (!ctx) throw GripperError("Modbus gripper " + config_.host + ": cannot create context: " + modbus_strerror(errno));
  ctx_ = ctx;
  modbus_set_slave(ctx, config_.slave_id);
  const auto us = static_cast<std::uint32_t>(config_.timeout * 1e6);
  modbus_set_response_timeout(ctx, us / 1000000, us % 1000000);
  if (modbus_connect(ctx) != 0) {
    const std::string e = modbus_strerror(errno);
    modbus_free(ctx);
    ctx_ = nullptr;
    throw GripperError("Modbus gripper " + config_.host + ":" + std::to_string(config_.port) + ": cannot connect: " + e);
  }
}

ModbusGripper::~ModbusGripper() {
  if (ctx_) {
    modbus_close(Ctx(ctx_));
    modbus_free(Ctx(ctx_));
  }
}

void ModbusGripper::Fail(const std::string& what) const {
  throw GripperError("Modbus gripper " + config_.host + ":" + std::to_string(config_.port) + ": " + what + " failed: " +
                     modbus_strerror(errno));
}

void ModbusGripper::Command(const plants::GripperCommand& c) {
  c.Validate();  // table 4.2 ranges, before anything is sent
  if (last_ && *last_ == c) return;
  const GripperRegisterMap& m = config_.map;
  const std::vector<std::pair<int, std::uint16_t>> fields{
      {m.inside_grip, c.inside_grip},
      {m.outside_grip, c.outside_grip},
      {m.speed_mm_s, static_cast<std::uint16_t>(c.speed_mm_s)},
      {m.force_n, static_cast<std::uint16_t>(c.force_n)},
      {m.distance_mm, static_cast<std::uint16_t>(c.distance_mm)},
      {m.activate_module, c.activate_module},
      {m.module_strength, static_cast<std::uint16_t>(c.module_strength)},
      {m.pad, static_cast<std::uint16_t>(static_cast<int>(c.pad))}};
  std::vector<std::pair<int, std::uint16_t>> sorted = fields;
  std::sort(sorted.begin(), sorted.end());
  const bool contiguous = sorted.back().first - sorted.front().first == static_cast<int>(sorted.size()) - 1;
  if (contiguous) {
    std::vector<std::uint16_t> block;
    for (const auto& f : sorted) block.push_back(f.second);
    if (modbus_write_registers(Ctx(ctx_), sorted.front().first, static_cast<int>(block.size()), block.data()) < 0)
      Fail("writing goal registers " + std::to_string(sorted.front().first) + "-" + std::to_string(sorted.back().first));
  } else {
    for (const auto& [address, value] : fields)
      if (modbus_write_register(Ctx(ctx_), address, value) < 0) Fail("writing goal register " + std::to_string(address));
  }
  if (m.goal_sequence >= 0) {
    sequence_ = (sequence_ + 1) & 0xFFFF;
    if (modbus_write_register(Ctx(ctx_), m.goal_sequence, static_cast<std::uint16_t>(sequence_)) < 0)
      Fail("writing goal_sequence register " + std::to_string(m.goal_sequence));
  }
  last_ = c;
}

plants::GripperState ModbusGripper::Poll() {
  const GripperRegisterMap& m = config_.map;
  int lo = 65536, hi = -1;
  for (const StatusRegister* r : {&m.jaw_width, &m.jaw_force, &m.vacuum_level, &m.object_detected})
    if (r->address >= 0) {
      lo = std::min(lo, r->address);
      hi = std::max(hi, r->address);
    }
  plants::GripperState s;
  if (last_) {
    s.vacuum_on = last_->activate_module;
    s.pad = last_->pad;
  }
  if (hi < 0) return s;
  if (hi - lo + 1 > MODBUS_MAX_READ_REGISTERS)
    throw GripperError("Modbus gripper: status registers " + std::to_string(lo) + "-" + std::to_string(hi) +
                       " span more than one read request (125 registers)");
  std::vector<std::uint16_t> regs(static_cast<std::size_t>(hi - lo + 1));
  const int n = m.status_in_input_registers
                    ? modbus_read_input_registers(Ctx(ctx_), lo, static_cast<int>(regs.size()), regs.data())
                    : modbus_read_registers(Ctx(ctx_), lo, static_cast<int>(regs.size()), regs.data());
  if (n != static_cast<int>(regs.size()))
    Fail(std::string("reading status ") + (m.status_in_input_registers ? "input" : "holding") + " registers " +
         std::to_string(lo) + "-" + std::to_string(hi));
  auto value = [&](const StatusRegister& r) { return r.address < 0 ? 0.0 : regs[r.address - lo] * r.scale; };
  s.jaw_width_m = value(m.jaw_width);
  s.jaw_force_n = value(m.jaw_force);
  s.vacuum_level = std::clamp(value(m.vacuum_level), 0.0, 1.0);
  s.object_detected = value(m.object_detected) != 0.0;
  // Hysteresis so a level hovering at one threshold does not chatter.
  sealed_ = sealed_ ? s.vacuum_level >= m.sealed_off : s.vacuum_level >= m.sealed_on;
  s.sealed = sealed_;
  s.part_attached = s.sealed || s.object_detected;
  return s;
}

}  // namespace tracepick::hardware
