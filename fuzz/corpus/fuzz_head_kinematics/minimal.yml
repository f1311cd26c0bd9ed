%YAML:1.0
---
model: activegaze_head_kinematics
baseline_m: 0.3
tilt_above_pan_m: 0.1
vergence_forward_m: 0.0
left_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0., 0. ]
right_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0., 0. ]
