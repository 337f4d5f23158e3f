// Uses the installed tracepick::bullet component: builds the simulated cell with no parts and
// reads the arm's joint positions at the plant's ports. Returns non-zero on a wrong value or an
// exception.
#include <exception>
#include <iostream>

#include <Eigen/Core>

#include "tracepick/plants/bullet/bullet_plant.h"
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
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "plant_consumer: " << e.what() << "\n";
    return 1;
  }
}
