#include "rtde_test_server.h"

#include <algorithm>
#include <chrono>

namespace tracepick::hardware::testing {

RtdeTestServer::RtdeTestServer() : listener_(0) { thread_ = std::thread([this] { Run(); }); }

RtdeTestServer::~RtdeTestServer() {
  stop_ = true;
  thread_.join();
}

void RtdeTestServer::Run() {
  // Accept with short timeouts so the destructor can stop the thread.
  while (!stop_) {
    try {
      TcpConnection c = listener_.Accept(0.05);
      std::lock_guard<std::mutex> lock(mutex_);
      connection_ = std::move(c);
      connected_ = true;
      cv_.notify_all();
      break;
    } catch (const TcpError&) {
    }
  }
  RtdePacketFramer framer(65535);
  std::uint8_t buffer[4096];
  while (!stop_) {
    std::size_t n = 0;
    try {
      n = connection_.Receive(buffer, sizeof buffer, 0.02);
    } catch (const TcpError&) {
      return;  // client gone or dropped by the test
    }
    framer.Append(buffer, n);
    while (auto p = framer.Next()) Handle(*p);
  }
}

void RtdeTestServer::Reply(std::uint8_t type, const std::vector<std::uint8_t>& payload) {
  const auto bytes = EncodePacket(type, payload);
  std::lock_guard<std::mutex> lock(mutex_);
  if (connection_.is_open()) connection_.SendAll(bytes.data(), bytes.size());
}

RtdeRecipe RtdeTestServer::MakeRecipe(std::uint8_t id, const std::string& names, bool input,
                                      std::vector<std::uint8_t>* reply) {
  RtdeRecipe r;
  r.id = id;
  r.names = SplitCommaList(names);
  std::vector<std::string> types;
  for (const std::string& n : r.names) {
    if (input && std::find(in_use.begin(), in_use.end(), n) != in_use.end()) {
      types.push_back("IN_USE");
    } else if (auto it = variables.find(n); it != variables.end()) {
      types.push_back(RtdeTypeName(it->second));
      r.types.push_back(it->second);
    } else {
      types.push_back("NOT_FOUND");
    }
  }
  ByteWriter w;
  w.PutU8(id);
  w.PutString(JoinCommaList(types));
  *reply = w.bytes();
  if (override_setup_reply) {
    *reply = next_setup_reply_override;
    override_setup_reply = false;
  }
  return r;
}

void RtdeTestServer::Handle(const RtdePacket& p) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requests_.push_back(p.type);
  }
  if (p.type == rtde_type::kDataPackage) {
    std::lock_guard<std::mutex> lock(mutex_);
    inputs_.push_back(DecodeDataPayload(input_recipe_, p.payload));
    cv_.notify_all();
    return;
  }
  if (p.type == rtde_type::kTextMessage) {
    std::lock_guard<std::mutex> lock(mutex_);
    texts_.push_back(DecodeTextMessage(p.payload));
    cv_.notify_all();
    return;
  }
  if (ignore_requests) return;
  ByteWriter w;
  ByteReader r(p.payload, "request");
  switch (p.type) {
    case rtde_type::kRequestProtocolVersion:
      requested_protocol_ = r.GetU16("protocol_version");
      w.PutU8(accept_protocol ? 1 : 0);
      break;
    case rtde_type::kGetUrControlVersion:
      for (std::uint32_t v : version) w.PutU32(v);
      break;
    case rtde_type::kSetupOutputs: {
      const double f = r.GetDouble("output_frequency");
      std::vector<std::uint8_t> reply;
      RtdeRecipe recipe = MakeRecipe(1, r.GetRest(), false, &reply);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        output_frequency_ = f;
        output_recipe_ = recipe;
      }
      Reply(p.type, reply);
      return;
    }
    case rtde_type::kSetupInputs: {
      std::vector<std::uint8_t> reply;
      RtdeRecipe recipe = MakeRecipe(2, r.GetRest(), true, &reply);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        input_recipe_ = recipe;
      }
      Reply(p.type, reply);
      return;
    }
    case rtde_type::kStart:
    case rtde_type::kPause: {
      std::lock_guard<std::mutex> lock(mutex_);
      started_ = p.type == rtde_type::kStart && accept_start;
    }
      w.PutU8(accept_start ? 1 : 0);
      break;
    default:
      return;
  }
  Reply(p.type, w.bytes());
}

void RtdeTestServer::WaitForClient(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [this] { return connected_; }))
    throw TcpError("RtdeTestServer: no client connected");
}

void RtdeTestServer::SendOutputs(const std::vector<RtdeValue>& values) {
  RtdeRecipe recipe = output_recipe();
  SendRaw(EncodePacket(rtde_type::kDataPackage, EncodeDataPayload(recipe, values)));
}

void RtdeTestServer::SendRaw(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  connection_.SendAll(bytes.data(), bytes.size());
}

void RtdeTestServer::SendText(const RtdeTextMessage& m) { SendRaw(EncodePacket(rtde_type::kTextMessage, EncodeTextMessage(m))); }

void RtdeTestServer::Drop() {
  std::lock_guard<std::mutex> lock(mutex_);
  connection_.Close();
}

std::vector<std::vector<RtdeValue>> RtdeTestServer::WaitForInputs(std::size_t count, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return inputs_.size() >= count; });
  return inputs_;
}

std::size_t RtdeTestServer::input_count() {
  std::lock_guard<std::mutex> lock(mutex_);
  return inputs_.size();
}

std::vector<RtdeValue> RtdeTestServer::WaitForInputCount(std::size_t count, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return inputs_.size() >= count; });
  if (inputs_.size() < count || inputs_.empty()) return {};
  return inputs_.back();
}

std::vector<std::vector<RtdeValue>> RtdeTestServer::WaitForInput(
    const std::function<bool(const std::vector<RtdeValue>&)>& match, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  std::size_t found = 0;
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    for (std::size_t i = 0; i < inputs_.size(); ++i)
      if (match(inputs_[i])) {
        found = i + 1;
        return true;
      }
    return false;
  });
  return {inputs_.begin(), inputs_.begin() + static_cast<std::ptrdiff_t>(found)};
}

std::vector<std::vector<RtdeValue>> RtdeTestServer::WaitForStopRequest(double timeout_s) {
  return WaitForInput(
      [](const std::vector<RtdeValue>& in) {
        return in.size() >= 7 && std::holds_alternative<std::int32_t>(in[6]) && std::get<std::int32_t>(in[6]) == -1;
      },
      timeout_s);
}

std::vector<std::vector<RtdeValue>> RtdeTestServer::inputs() {
  std::lock_guard<std::mutex> lock(mutex_);
  return inputs_;
}
std::vector<RtdeTextMessage> RtdeTestServer::texts() {
  std::lock_guard<std::mutex> lock(mutex_);
  return texts_;
}
std::vector<std::uint8_t> RtdeTestServer::requests() {
  std::lock_guard<std::mutex> lock(mutex_);
  return requests_;
}
RtdeRecipe RtdeTestServer::output_recipe() {
  std::lock_guard<std::mutex> lock(mutex_);
  return output_recipe_;
}
RtdeRecipe RtdeTestServer::input_recipe() {
  std::lock_guard<std::mutex> lock(mutex_);
  return input_recipe_;
}
double RtdeTestServer::output_frequency() {
  std::lock_guard<std::mutex> lock(mutex_);
  return output_frequency_;
}
std::uint16_t RtdeTestServer::requested_protocol() {
  std::lock_guard<std::mutex> lock(mutex_);
  return requested_protocol_;
}
bool RtdeTestServer::started() {
  std::lock_guard<std::mutex> lock(mutex_);
  return started_;
}

}  // namespace tracepick::hardware::testing
