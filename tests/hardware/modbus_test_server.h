#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>

namespace tracepick::hardware::testing {

/// A real Modbus TCP server (libmodbus) on 127.0.0.1 with an ephemeral port, in a thread: 200
/// holding and 200 input registers, one client at a time.
class ModbusTestServer {
 public:
  ModbusTestServer();
  ~ModbusTestServer();
  ModbusTestServer(const ModbusTestServer&) = delete;
  ModbusTestServer& operator=(const ModbusTestServer&) = delete;

  int port() const { return port_; }
  std::atomic<bool> respond{true};  ///< false: requests time out
  std::uint16_t holding(int address);
  void SetInput(int address, std::uint16_t value);
  int writes() const { return writes_; }  ///< write requests (0x06, 0x10) answered

 private:
  void Run();
  void* ctx_ = nullptr;      // modbus_t
  void* mapping_ = nullptr;  // modbus_mapping_t
  int listen_fd_ = -1;
  int port_ = 0;
  std::mutex mutex_;
  std::atomic<bool> stop_{false};
  std::atomic<int> writes_{0};
  std::thread thread_;
};

}  // namespace tracepick::hardware::testing
