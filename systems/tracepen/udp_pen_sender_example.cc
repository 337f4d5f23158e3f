// A tiny TracePen bridge example: sends PenDatagram v1 (pen_datagram.h) over UDP. A real bridge
// replaces the circle below with the tracker SDK's pose callback (e.g. an OpenVR/SteamVR
// TrackedDevicePose, converted to metres and a w, x, y, z quaternion of the tip frame).
//
//   udp_pen_sender_example [address=127.0.0.1] [port=30555] [count=500] [rate_hz=100]
//
// It moves the tip on a 5 cm circle and presses the button once per second for 0.1 s.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "tracepick/systems/tracepen/udp_pen_receiver.h"

int main(int argc, char** argv) {
  using namespace tracepick::tracepen;
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << "usage: udp_pen_sender_example [address] [port 1-65535] [count >= 0] [rate_hz (0, 1000]]\n"
                 "Sends pen datagrams (systems/tracepen/pen_datagram.h) to a LivePenSource: a template for a\n"
                 "bridge from a tracker SDK. Defaults: 127.0.0.1 30555 500 100.\n";
    return 0;
  }
  const std::string address = argc > 1 ? argv[1] : "127.0.0.1";
  const int port = argc > 2 ? std::atoi(argv[2]) : 30555;
  const int count = argc > 3 ? std::atoi(argv[3]) : 500;
  const double rate = argc > 4 ? std::atof(argv[4]) : 100.0;
  if (port <= 0 || port > 65535 || count < 0 || !(rate > 0.0 && rate <= 1000.0)) {
    std::cerr << "usage: udp_pen_sender_example [address] [port 1-65535] [count >= 0] [rate_hz (0, 1000]]\n";
    return 2;
  }
  try {
    UdpPenSender sender(address, static_cast<std::uint16_t>(port));
    for (int i = 0; i < count; ++i) {
      const double t = i / rate;
      PenDatagram d;
      d.sequence = static_cast<std::uint32_t>(i + 1);
      d.timestamp = t;
      d.p_PT = Eigen::Vector3d(0.5 + 0.05 * std::cos(t), 0.05 * std::sin(t), 0.1);
      d.q_PT = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
      d.button = std::fmod(t, 1.0) < 0.1;
      d.tracking = true;
      sender.Send(d);
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / rate));
    }
  } catch (const std::exception& e) {
    std::cerr << "udp_pen_sender_example: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
