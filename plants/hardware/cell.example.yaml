# tracepick hardware cell (format: plants/hardware/README.md). Unknown keys are errors.
control_period: 0.002          # s; 0.002 e-Series (500 Hz), 0.008 CB3 (125 Hz)
camera_period: 0.5             # s between depth captures
# urdf: ur10/ur10.urdf         # FK for X_R_tcp / X_R_tcp_s / X_R_tcp_c (relative: models/)
robot:
  host: 192.168.1.10
  rtde_port: 30004
  secondary_port: 30002
  joint_limits: thesis_table_4_1   # client-side position/velocity/acceleration limits
  workspace: {min: [-1.3, -1.3, -0.05], max: [1.3, 1.3, 1.6]}   # jaw TCP box in R (m)
  missed_state_cycles: 3       # no RTDE state package for this many cycles -> stop
  command_timeout: 0.05        # s without a new command from the diagram -> stop
  stop_deceleration: 2.0       # rad/s^2 for stopj
  lookahead_time: 0.1          # servoj
  servo_gain: 300              # servoj
  double_register_base: 24     # targets in input_double_register_24..29, movej v/a in 30/31 (0-23: fieldbus/PLC on e-Series)
  sequence_register: 24        # input_int_register_24: command sequence, -1 = stop; 25: mode (0 servo, k > 0 movej k)
  # home: [2.12, -1.5708, 1.5708, 4.7124, -1.5708, 0.0]   # rad: tracepick run moves here with movej first
  movej_speed: 0.25            # that movej at 25 % of the joint_limits' velocity and acceleration
  background_cycle: false      # false: the plant cycles the driver, one target per state package
                               # (tracepick run needs this); true: the driver cycles on its own thread
gripper:
  host: 192.168.1.20
  port: 502
  slave_id: 1
  timeout: 0.1                 # s per Modbus request; a timeout is a fault
  goal:                        # holding registers, thesis table 4.2 units
    inside_grip: 0
    outside_grip: 1
    speed_mm_s: 2
    force_n: 3
    distance_mm: 4
    activate_module: 5
    module_strength: 6
    pad: 7                     # 0 L, 1 M, 2 S
    goal_sequence: 8           # incremented after each new goal (-1: not used)
  status:
    registers: input           # input (0x04) or holding (0x03)
    jaw_width: {address: 100, scale: 1.0e-4}     # m per count
    jaw_force: {address: 101, scale: 0.1}        # N per count
    vacuum_level: {address: 102, scale: 1.0e-3}  # 0..1 per count
    object_detected: {address: 103}
  sealed_on: 0.6               # vacuum level at which the pad counts as sealed
  sealed_off: 0.4              # ... and below which it no longer does (hysteresis)
camera:
  type: replay                 # none | replay (aravis cameras are their own block)
  replay: recordings/bin1/frames.yaml
tracepen:                      # the pick diagram's pen source (tracepick run)
  source: udp                  # none | udp (live stream from the tracker bridge) | replay (a recording)
  address: 0.0.0.0             # udp: address to bind
  port: 5005                   # udp: port the bridge sends PenDatagrams to
  calibration: pen_calibration.json   # X_RP from `tracepick calibrate tracepen` (relative to this file)
  timeout: 0.1                 # s without a sample -> tracking invalid
  poll_period: 0.005           # udp: s between receiver polls
  # replay: recordings/pen1.csv   # replay only: CSV or JSON lines (systems/tracepen/replay_pen_source.h)
cell:                          # the planner's collision model (default: the simulated cell's layout)
  table: {size: [2.0, 2.0, 0.05], centre_xy: [0.3, 0.0]}          # m; top face at z = 0 of R
  bin: {inner_size: [0.6, 0.4, 0.2], wall_thickness: 0.01, position: [0.75, 0.0, 0.01], rpy: [0, 0, 0]}
                               # position: centre of the inner floor in R (m); rpy: rad
# pick_config: pick.yaml       # sequencer / planner / policy / models: the `tracepick simulate` config format
