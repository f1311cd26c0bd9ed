%YAML:1.0
---
# A head configuration (docs/devices.md): four Dynamixel X-series servos on one bus, a Sony
# FCB-IX11A zoom camera on VISCA, two V4L2 cameras, and the calibration files (paths relative to
# this file). Angles in degrees. Try it on the emulators:
#   activegaze-cli emulate dynamixel --link /tmp/ttyDXL &
#   activegaze-cli emulate visca --link /tmp/ttyVISCA &
#   activegaze-cli run --scenario resources/scenarios/look_at_cup.json --realtime \
#       --head resources/heads/example_head.yml --report r.json
name: "example head"
motors:
  driver: dynamixel
  port: "/tmp/ttyDXL"
  baud: 1000000
  # id: the servo's ID; direction: 1, or -1 for a servo mounted the other way round;
  # offset_deg: the joint angle when the servo is at its centre (tick 2048);
  # min_deg/max_deg: narrower limits than the head's own (optional); max_velocity_deg_s: the
  # servo's velocity limit (written into it).
  pan: { id: 1, direction: 1, offset_deg: 0.0, min_deg: -80.0, max_deg: 80.0, max_velocity_deg_s: 229.0 }
  tilt: { id: 2, direction: 1, offset_deg: 0.0, min_deg: -40.0, max_deg: 40.0, max_velocity_deg_s: 229.0 }
  left_vergence: { id: 3, direction: 1, offset_deg: 0.0, max_velocity_deg_s: 258.0 }
  right_vergence: { id: 4, direction: 1, offset_deg: 0.0, max_velocity_deg_s: 258.0 }
zoom:
  driver: visca
  port: "/tmp/ttyVISCA"
  baud: 9600
  # The lens's own zoom table, if its manual gives one or it was measured (decimal positions;
  # without these two lines the FCB-IX11A table, docs/devices.md):
  magnifications: [1, 2, 4, 6, 8, 10]
  positions: [0, 8894, 13088, 14866, 15839, 16384]
cameras:
  # latency_s: from the exposure to the frame's arrival (a USB camera: about one frame); the
  # frame gets the joint angles of that instant from the encoders' history.
  left: { device: "/dev/video0", width: 320, height: 240, fps: 30, exposure: -1, latency_s: 0.033 }
  right: { device: "/dev/video1", width: 320, height: 240, fps: 30, exposure: -1, latency_s: 0.033 }
calibration:
  camera: "../cameras/default_320x240.yml"
