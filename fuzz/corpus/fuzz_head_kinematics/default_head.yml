%YAML:1.0
---
model: activegaze_head_kinematics
baseline_m: 2.9999999999999999e-01
tilt_above_pan_m: 1.0000000000000001e-01
vergence_forward_m: 0.
left_camera:
   offset_m: [ 0., 0., 2.9999999999999999e-02 ]
   rotation_deg: [ 0., 0., 0. ]
right_camera:
   offset_m: [ 0., 0., 2.9999999999999999e-02 ]
   rotation_deg: [ 0., 0., 0. ]
joint_limits_deg:
   pan: [ -90., 90. ]
   tilt: [ -45., 45. ]
   left_vergence: [ -45., 10. ]
   right_vergence: [ -10., 45. ]
