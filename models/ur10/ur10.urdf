<?xml version="1.0"?>
<!--
  UR10 (CB3) with the modular gripper of the thesis (parallel jaw + vacuum pad + eye-in-hand
  camera). Own file, SI units (m, kg, kg m^2, rad, rad/s, N m, N, m/s). Frame table and sources:
  README.md next to this file.

  Arm kinematics: UR's standard DH parameters (d1 0.1273, a2 -0.612, a3 -0.5723, d4 0.163941,
  d5 0.1157, d6 0.0922; alpha1 = pi/2, alpha4 = pi/2, alpha5 = -pi/2). Every link frame is a DH
  frame with its own Tx(a_i) Rx(alpha_i) moved into the next joint origin:
      joint i origin = Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i), axis z,
  so the chain base_link -> tool0 is exactly the DH product A1...A6.

  Base convention: base_link IS the UR controller's "base" frame (DH frame 0; RTDE TCP poses are
  expressed in it). ros-industrial ur_description turns its base_link by pi about z against
  "base" (x_ros = -x_here, y_ros = -y_here); this model has no such flip.
  tool0 = DH frame 6 = the controller's flange frame with zero TCP (z out of the flange);
  flange follows ROS-Industrial (x out of the flange).

  Masses: ros-industrial/universal_robot ur_description/config/ur10/physical_parameters.yaml
  (base 4.0 "might be incorrect", 7.778, 12.93, 3.87, 1.96, 1.96, 0.202 kg); inertias are solid
  cylinders/boxes of the sizes noted per link (approximate). Collision shapes are primitives that
  cover each link generously (approximate outer dimensions of a UR10 CB3).

  Limits: +-2 pi on every arm joint; velocity 120 deg/s (base, shoulder) and 180 deg/s (others);
  effort 330/330/150/56/56/56 N m (UR10 manual, via Universal_Robots_ROS2_Description
  config/ur10/joint_limits.yaml).

  Modular gripper (plausible dimensions, mounted on tool0; lengths along tool0 z):
    gripper_body      120 x 80 x 90 mm housing (x, y, z), 0.9 kg, from the flange face.
    fingers           20 x 10 x 60 mm each, sliding along tool0 +y (left) / -y (right) from the
                      body's lower face at z = 90 mm; q = 0..0.02 m each, jaw gap = 2 q = 0..40 mm.
                      finger_right_joint mimics finger_left_joint (multiplier 1).
    tcp               jaw tip centre: (0, 0, 0.150) in tool0, axes as tool0.
    vacuum pad        tube 12 mm diameter at x = +45 mm from the jaw axis, and one of three
                      interchangeable cups (thesis 4.2.1) on its end: L 30 mm x 12 mm; M 10 mm x
                      8 mm on a 13 mm x 4 mm fitting (G1/8-like); S 6 mm x 6 mm on an 8 mm x 6 mm
                      fitting (M5-like). Every cup's lip is 10 mm beyond the jaw tips so the jaws
                      stay clear while suctioning. The visual shows the L cup.
    tcp_s             vacuum pad tip: (0.045, 0, 0.160) in tool0, axes as tool0.
    camera            RealSense D435i-sized box (25 x 90 x 25 mm, 72 g) on a bracket at the body's
                      -x side, looking along tool0 +z.
    tcp_c             camera optical frame at the front (glass) face: (-0.0875, 0, 0.070) in tool0,
                      OpenCV convention z forward (= tool0 z), x right (= -tool0 y), y down
                      (= tool0 x, towards the jaws): rpy (0, 0, -pi/2) from the mount.
  The real camera extrinsics come from hand-eye calibration; tcp_c is the nominal design value.
-->
<robot name="ur10_modular_gripper">

  <!-- ============================== arm ============================== -->

  <link name="base_link">
    <!-- cylinder r 0.09, h 0.086 -->
    <inertial>
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0105653" ixy="0" ixz="0" iyy="0.0105653" iyz="0" izz="0.0162"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.086"/></geometry>
    </visual>
    <collision name="base_plate">
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.086"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1273" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.0943951023931953" effort="330"/>
  </joint>

  <!-- Frame on the base axis at height d1; the shoulder-lift axis is -y here. -->
  <link name="shoulder_link">
    <!-- cylinder r 0.075, h 0.178 -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="7.778"/>
      <inertia ixx="0.0314743" ixy="0" ixz="0" iyy="0.0314743" iyz="0" izz="0.0218756"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.12"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 -0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.075" length="0.235"/></geometry>
    </visual>
    <collision name="pan_housing">
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.12"/></geometry>
    </collision>
    <collision name="lift_housing">
      <origin xyz="0 -0.0425 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.075" length="0.235"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.0943951023931953" effort="330"/>
  </joint>

  <!-- z = shoulder axis; the arm runs along -x to the elbow at x = a2; its tube sits 0.220941 m
       out along z (ur_description's shoulder offset). -->
  <link name="upper_arm_link">
    <!-- cylinder r 0.075, h 0.612 along x -->
    <inertial>
      <origin xyz="-0.306 0 0.220941" rpy="0 0 0"/>
      <mass value="12.93"/>
      <inertia ixx="0.0363656" ixy="0" ixz="0" iyy="0.421754" iyz="0" izz="0.421754"/>
    </inertial>
    <visual>
      <origin xyz="-0.306 0 0.220941" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.612"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.12"/></geometry>
    </visual>
    <collision name="tube">
      <origin xyz="-0.306 0 0.220941" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.612"/></geometry>
    </collision>
    <collision name="shoulder_end">
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.612 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>

  <!-- z = elbow axis; the forearm runs along -x to wrist 1 at (a3, 0, d4); its tube sits
       0.049041 m out along z. -->
  <link name="forearm_link">
    <!-- cylinder r 0.05, h 0.5723 along x -->
    <inertial>
      <origin xyz="-0.28615 0 0.049041" rpy="0 0 0"/>
      <mass value="3.87"/>
      <inertia ixx="0.0048375" ixy="0" ixz="0" iyy="0.108046" iyz="0" izz="0.108046"/>
    </inertial>
    <visual>
      <origin xyz="-0.28615 0 0.049041" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.5723"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.29"/></geometry>
    </visual>
    <collision name="tube">
      <origin xyz="-0.28615 0 0.049041" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.5723"/></geometry>
    </collision>
    <collision name="elbow_housing">
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.29"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.5723 0 0.163941" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="56"/>
  </joint>

  <!-- z = wrist-1 axis; the wrist-2 axis is the y axis of this frame. -->
  <link name="wrist_1_link">
    <!-- cylinder r 0.047, h 0.17 -->
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="1.96"/>
      <inertia ixx="0.00580274" ixy="0" ixz="0" iyy="0.00580274" iyz="0" izz="0.00216482"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.047" length="0.17"/></geometry>
    </visual>
    <collision name="housing">
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.047" length="0.17"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.1157 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="56"/>
  </joint>

  <!-- z = wrist-2 axis; the wrist-3 axis is the y axis of this frame, the flange at y = d6. -->
  <link name="wrist_2_link">
    <!-- cylinder r 0.047, h 0.16 -->
    <inertial>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <mass value="1.96"/>
      <inertia ixx="0.00526374" ixy="0" ixz="0" iyy="0.00526374" iyz="0" izz="0.00216482"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.047" length="0.16"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.0175 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.047" length="0.129"/></geometry>
    </visual>
    <collision name="housing">
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.047" length="0.16"/></geometry>
    </collision>
    <collision name="wrist_3_housing">
      <origin xyz="0 0.0175 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.047" length="0.129"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0.0922 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="56"/>
  </joint>

  <!-- Origin on the flange face, z out of the flange (= tool0 = DH frame 6). -->
  <link name="wrist_3_link">
    <!-- cylinder r 0.045, h 0.02 -->
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.202"/>
      <inertia ixx="0.000108996" ixy="0" ixz="0" iyy="0.000108996" iyz="0" izz="0.000204525"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.02"/></geometry>
    </visual>
    <collision name="flange_disc">
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.02"/></geometry>
    </collision>
  </link>

  <!-- ROS-Industrial flange frame: x out of the flange. -->
  <joint name="wrist_3_link-flange" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="flange"/>

  <!-- tool0: z out of the flange; equals wrist_3_link (the two rotations cancel). -->
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="tool0"/>

  <!-- ========================= modular gripper ========================= -->

  <joint name="tool0-gripper_body" type="fixed">
    <parent link="tool0"/>
    <child link="gripper_body"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="gripper_body">
    <!-- box 0.12 x 0.08 x 0.09 -->
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0010875" ixy="0" ixz="0" iyy="0.0016875" iyz="0" izz="0.00156"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.12 0.08 0.09"/></geometry>
    </visual>
    <collision name="housing">
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.12 0.08 0.09"/></geometry>
    </collision>
  </link>

  <!-- Finger frames sit on the jaw's inner face at the body's lower face; q is each finger's
       travel from the centre, so the jaw gap is 2 q. -->
  <joint name="finger_left_joint" type="prismatic">
    <parent link="gripper_body"/>
    <child link="finger_left_link"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.02" velocity="0.05" effort="100"/>
  </joint>

  <link name="finger_left_link">
    <!-- box 0.02 x 0.01 x 0.06 -->
    <inertial>
      <origin xyz="0 0.005 0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.54167e-05" ixy="0" ixz="0" iyy="1.66667e-05" iyz="0" izz="2.08333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0.005 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </visual>
    <collision name="jaw">
      <origin xyz="0 0.005 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </collision>
  </link>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper_body"/>
    <child link="finger_right_link"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.02" velocity="0.05" effort="100"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>

  <link name="finger_right_link">
    <!-- box 0.02 x 0.01 x 0.06 -->
    <inertial>
      <origin xyz="0 -0.005 0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.54167e-05" ixy="0" ixz="0" iyy="1.66667e-05" iyz="0" izz="2.08333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.005 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </visual>
    <collision name="jaw">
      <origin xyz="0 -0.005 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </collision>
  </link>

  <joint name="gripper_body-tcp" type="fixed">
    <parent link="gripper_body"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>

  <joint name="gripper_body-vacuum_pad_link" type="fixed">
    <parent link="gripper_body"/>
    <child link="vacuum_pad_link"/>
    <origin xyz="0.045 0 0.09" rpy="0 0 0"/>
  </joint>

  <link name="vacuum_pad_link">
    <!-- cylinder r 0.015, h 0.07 -->
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.32292e-05" ixy="0" ixz="0" iyy="2.32292e-05" iyz="0" izz="5.625e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.029" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.058"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.064" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.012"/></geometry>
    </visual>
    <collision name="tube">
      <origin xyz="0 0 0.029" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.058"/></geometry>
    </collision>
    <!-- The interchangeable cups (plants/plant_ports.h PadOfCollision: the plant and the planner
         use the mounted pad's shapes only). Each ends at tcp_s, 12 mm below the tube. -->
    <collision name="pad_L">
      <origin xyz="0 0 0.064" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.012"/></geometry>
    </collision>
    <collision name="pad_M">
      <origin xyz="0 0 0.066" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.008"/></geometry>
    </collision>
    <collision name="pad_M_fitting">
      <origin xyz="0 0 0.060" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0065" length="0.004"/></geometry>
    </collision>
    <collision name="pad_S">
      <origin xyz="0 0 0.067" rpy="0 0 0"/>
      <geometry><cylinder radius="0.003" length="0.006"/></geometry>
    </collision>
    <collision name="pad_S_fitting">
      <origin xyz="0 0 0.061" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.006"/></geometry>
    </collision>
  </link>

  <joint name="vacuum_pad_link-tcp_s" type="fixed">
    <parent link="vacuum_pad_link"/>
    <child link="tcp_s"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
  </joint>
  <link name="tcp_s"/>

  <!-- Mount frame on the body's -x face at mid height. -->
  <joint name="gripper_body-camera_mount_link" type="fixed">
    <parent link="gripper_body"/>
    <child link="camera_mount_link"/>
    <origin xyz="-0.06 0 0.045" rpy="0 0 0"/>
  </joint>

  <link name="camera_mount_link">
    <!-- bracket 0.05 kg + camera 0.072 kg, as a box 0.04 x 0.09 x 0.03 -->
    <inertial>
      <origin xyz="-0.02 0 0.01" rpy="0 0 0"/>
      <mass value="0.122"/>
      <inertia ixx="9.15e-05" ixy="0" ixz="0" iyy="2.54167e-05" iyz="0" izz="9.86167e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.0075 0 0" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.03"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.0275 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.025 0.09 0.025"/></geometry>
    </visual>
    <collision name="bracket">
      <origin xyz="-0.0075 0 0" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.03"/></geometry>
    </collision>
    <collision name="camera">
      <origin xyz="-0.0275 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.025 0.09 0.025"/></geometry>
    </collision>
  </link>

  <joint name="camera_mount_link-tcp_c" type="fixed">
    <parent link="camera_mount_link"/>
    <child link="tcp_c"/>
    <origin xyz="-0.0275 0 0.025" rpy="0 0 -1.5707963267948966"/>
  </joint>
  <link name="tcp_c"/>

</robot>
