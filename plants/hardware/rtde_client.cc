#include "tracepick/plants/hardware/rtde_client.h"

#include <chrono>

namespace tracepick::hardware {

RtdeClient::RtdeClient(const std::string& host, int port, double timeout_s, std::size_t max_package_size)
    : peer_(host + ":" + std::to_string(port)), timeout_s_(timeout_s), framer_(max_package_size) {
  try {
    connection_ = TcpConnection::Connect(host, port, timeout_s);
  } catch (const TcpError& e) {
    throw RtdeError(std::string("RTDE: ") + e.what());
  }
}

void RtdeClient::Send(std::uint8_t type, const std::vector<std::uint8_t>& payload) {
  const std::vector<std::uint8_t> bytes = EncodePacket(type, payload);
  try {
    connection_.SendAll(bytes.data(), bytes.size());
  } catch (const TcpError& e) {
    connection_.Close();
    throw RtdeError("RTDE " + peer_ + ": " + e.what());
  }
}

void RtdeClient::HandleAsync(RtdePacket&& p) {
  if (p.type == rtde_type::kDataPackage) {
    if (!output_recipe_)
      throw RtdeError("RTDE " + peer_ + ": data package before any output recipe was set up");
    // Decode now so a malformed package fails where it arrived, not later.
    DecodeDataPayload(*output_recipe_, p.payload);
    latest_output_ = std::move(p.payload);
    ++packages_received_;
  } else if (p.type == rtde_type::kTextMessage) {
    messages_.push_back(DecodeTextMessage(p.payload));
  } else {
    throw RtdeError("RTDE " + peer_ + ": unexpected package " + RtdeTypeLabel(p.type) + " of " +
                    std::to_string(p.payload.size()) + " payload bytes");
  }
}

std::optional<RtdePacket> RtdeClient::Pump(double wait_s, std::uint8_t reply_type) {
  std::uint8_t buffer[4096];
  std::size_t n = 0;
  try {
    n = connection_.Receive(buffer, sizeof buffer, wait_s);
  } catch (const TcpError& e) {
    connection_.Close();
    std::string what = e.what();
    if (framer_.buffered() > 0) what += " in the middle of a package (" + std::to_string(framer_.buffered()) + " bytes)";
    throw RtdeError("RTDE " + peer_ + ": " + what);
  }
  framer_.Append(buffer, n);
  std::optional<RtdePacket> reply;
  while (auto p = framer_.Next()) {
    if (reply_type != 0 && p->type == reply_type && !reply) {
      reply = std::move(*p);
    } else {
      HandleAsync(std::move(*p));
    }
  }
  return reply;
}

RtdePacket RtdeClient::AwaitReply(std::uint8_t type) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s_);
  while (true) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0)
      throw RtdeError("RTDE " + peer_ + ": no reply " + RtdeTypeLabel(type) + " within " + std::to_string(timeout_s_) +
                      " s");
    // A data package is a valid reply to nothing but can come any time after Start; other
    // package types are protocol errors (HandleAsync).
    if (auto reply = Pump(left, type)) return std::move(*reply);
  }
}

bool RtdeClient::RequestProtocolVersion(std::uint16_t version) {
  ByteWriter w;
  w.PutU16(version);
  Send(rtde_type::kRequestProtocolVersion, w.bytes());
  const RtdePacket reply = AwaitReply(rtde_type::kRequestProtocolVersion);
  ByteReader r(reply.payload, "protocol version reply");
  const std::uint8_t accepted = r.GetU8("accepted");
  r.ExpectEnd();
  return accepted != 0;
}

UrControlVersion RtdeClient::GetUrControlVersion() {
  Send(rtde_type::kGetUrControlVersion, {});
  const RtdePacket reply = AwaitReply(rtde_type::kGetUrControlVersion);
  ByteReader r(reply.payload, "URControl version reply");
  UrControlVersion v;
  v.major = r.GetU32("major");
  v.minor = r.GetU32("minor");
  v.bugfix = r.GetU32("bugfix");
  v.build = r.GetU32("build");
  r.ExpectEnd();
  return v;
}

void RtdeClient::SendTextMessage(const RtdeTextMessage& message) {
  Send(rtde_type::kTextMessage, EncodeTextMessage(message));
}

RtdeRecipe RtdeClient::CheckSetupReply(const RtdePacket& reply, const std::vector<std::string>& names,
                                       const char* what) {
  ByteReader r(reply.payload, std::string(what) + " setup reply");
  RtdeRecipe recipe;
  recipe.id = r.GetU8("recipe_id");
  recipe.names = names;
  const std::vector<std::string> types = SplitCommaList(r.GetRest());
  if (types.size() != names.size())
    throw RtdeError("RTDE " + peer_ + ": " + what + " setup reply lists " + std::to_string(types.size()) +
                    " types for " + std::to_string(names.size()) + " requested variables (" + JoinCommaList(names) + ")");
  std::string bad;
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i] == "NOT_FOUND" || types[i] == "IN_USE") bad += (bad.empty() ? "" : ", ") + names[i] + " " + types[i];
  if (!bad.empty()) throw RtdeError("RTDE " + peer_ + ": " + what + " recipe refused: " + bad);
  for (const std::string& t : types) recipe.types.push_back(ParseRtdeType(t));
  if (recipe.id == 0)
    throw RtdeError("RTDE " + peer_ + ": " + what + " setup reply has recipe id 0 (invalid)");
  return recipe;
}

RtdeRecipe RtdeClient::SetupOutputs(const std::vector<std::string>& names, double frequency_hz) {
  if (names.empty()) throw RtdeError("RTDE: output recipe without variables");
  ByteWriter w;
  w.PutDouble(frequency_hz);
  w.PutString(JoinCommaList(names));
  Send(rtde_type::kSetupOutputs, w.bytes());
  output_recipe_ = CheckSetupReply(AwaitReply(rtde_type::kSetupOutputs), names, "output");
  return *output_recipe_;
}

RtdeRecipe RtdeClient::SetupInputs(const std::vector<std::string>& names) {
  if (names.empty()) throw RtdeError("RTDE: input recipe without variables");
  ByteWriter w;
  w.PutString(JoinCommaList(names));
  Send(rtde_type::kSetupInputs, w.bytes());
  return CheckSetupReply(AwaitReply(rtde_type::kSetupInputs), names, "input");
}

void RtdeClient::Start() {
  Send(rtde_type::kStart, {});
  const RtdePacket reply = AwaitReply(rtde_type::kStart);  // ByteReader keeps a reference
  ByteReader r(reply.payload, "start reply");
  const bool ok = r.GetU8("accepted") != 0;
  r.ExpectEnd();
  if (!ok) throw RtdeError("RTDE " + peer_ + ": the controller refused to start synchronisation");
}

void RtdeClient::Pause() {
  Send(rtde_type::kPause, {});
  const RtdePacket reply = AwaitReply(rtde_type::kPause);  // ByteReader keeps a reference
  ByteReader r(reply.payload, "pause reply");
  const bool ok = r.GetU8("accepted") != 0;
  r.ExpectEnd();
  if (!ok) throw RtdeError("RTDE " + peer_ + ": the controller refused to pause");
}

void RtdeClient::SendInputs(const RtdeRecipe& recipe, const std::vector<RtdeValue>& values) {
  Send(rtde_type::kDataPackage, EncodeDataPayload(recipe, values));
}

std::optional<std::vector<RtdeValue>> RtdeClient::ReceiveOutputs(double wait_s) {
  if (!output_recipe_) throw RtdeError("RTDE: ReceiveOutputs before SetupOutputs");
  if (!latest_output_) Pump(wait_s, 0);
  // Drain what is already there without waiting: only the newest state matters.
  while (latest_output_ || framer_.buffered() > 0) {
    const std::uint64_t before = packages_received_;
    const std::size_t buffered = framer_.buffered();
    Pump(0.0, 0);
    if (packages_received_ == before && framer_.buffered() == buffered) break;
  }
  if (!latest_output_) return std::nullopt;
  std::vector<RtdeValue> values = DecodeDataPayload(*output_recipe_, *latest_output_);
  latest_output_.reset();
  return values;
}

std::vector<RtdeTextMessage> RtdeClient::TakeTextMessages() {
  std::vector<RtdeTextMessage> out = std::move(messages_);
  messages_.clear();
  return out;
}

}  // namespace tracepick::hardware
