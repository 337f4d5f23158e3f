#include "modbus_test_server.h"

#include <modbus/modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace tracepick::hardware::testing {
namespace {
modbus_t* Ctx(void* p) { return static_cast<modbus_t*>(p); }
modbus_mapping_t* Map(void* p) { return static_cast<modbus_mapping_t*>(p); }
}  // namespace

ModbusTestServer::ModbusTestServer() {
  ctx_ = modbus_new_tcp("127.0.0.1", 0);
  mapping_ = modbus_mapping_new(0, 0, 200, 200);
  listen_fd_ = modbus_tcp_listen(Ctx(ctx_), 1);
  sockaddr_in a{};
  socklen_t len = sizeof a;
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { Run(); });
}

ModbusTestServer::~ModbusTestServer() {
  stop_ = true;
  thread_.join();
  close(listen_fd_);
  modbus_mapping_free(Map(mapping_));
  modbus_free(Ctx(ctx_));
}

std::uint16_t ModbusTestServer::holding(int address) {
  std::lock_guard<std::mutex> l(mutex_);
  return Map(mapping_)->tab_registers[address];
}

void ModbusTestServer::SetInput(int address, std::uint16_t value) {
  std::lock_guard<std::mutex> l(mutex_);
  Map(mapping_)->tab_input_registers[address] = value;
}

void ModbusTestServer::Run() {
  pollfd p{listen_fd_, POLLIN, 0};
  while (!stop_ && poll(&p, 1, 20) <= 0) {
  }
  if (stop_) return;
  int fd = listen_fd_;
  if (modbus_tcp_accept(Ctx(ctx_), &fd) < 0) return;
  std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
  while (!stop_) {
    pollfd c{modbus_get_socket(Ctx(ctx_)), POLLIN, 0};
    if (poll(&c, 1, 20) <= 0) continue;
    const int n = modbus_receive(Ctx(ctx_), query);
    if (n < 0) break;  // client gone
    if (n == 0 || !respond) continue;
    if (query[7] == 0x06 || query[7] == 0x10) ++writes_;  // function code after the MBAP header
    std::lock_guard<std::mutex> l(mutex_);
    modbus_reply(Ctx(ctx_), query, n, Map(mapping_));
  }
  close(modbus_get_socket(Ctx(ctx_)));
}

}  // namespace tracepick::hardware::testing
