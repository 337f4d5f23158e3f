// Uses the installed tracepick::bullet component: builds the simulated cell with no parts and
// reads the arm's joint positions at the plant's ports. Returns non-zero on a wrong value or an
// exception.
#include <exception>
#include <iostream>

#include <Eigen/Core>

#include "tracepick/plants/bullet/bullet_plant.h"
#include "tracepick/plants/hardware/cell_config_yaml.h"
#include "tracepick/plants/plant_ports.h"

int main() {
  try {
    const tracepick::bullet::BulletPlant plant(tracepick::bullet::CellConfig{}, tracepick::bullet::Scene{});
    auto context = plant.CreateDefaultContext();
    const Eigen::VectorXd q =
        plant.GetOutputPort(tracepick::plants::port_names::kJointPosition).Eval(*context);
    if (q.size() != tracepick::plants::kArmJointCount || !q.allFinite()) {
      std::cerr << "plant_consumer: unexpected joint_position " << q.transpose() << "\n";
      return 1;
    }
    std::cout << "plant_consumer: joint_position = " << q.transpose() << "\n";
    // The hardware component: a cell config without a robot host is refused with a message.
    try {
      (void)tracepick::hardware::ParseCellConfig("robot: {rtde_port: 30004}\n");
      std::cerr << "plant_consumer: a cell config without robot.host was accepted\n";
      return 1;
    } catch (const std::exception& e) {
      std::cout << "plant_consumer: hardware config check: " << e.what() << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "plant_consumer: " << e.what() << "\n";
    return 1;
  }
}
