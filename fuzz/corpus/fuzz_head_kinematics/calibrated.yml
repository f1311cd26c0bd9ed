%YAML:1.0
---
# A calibrated head: every offset and rotation non-zero, narrowed limits.
model: activegaze_head_kinematics
baseline_m: 3.0123456789012345e-01
tilt_above_pan_m: 9.8765432100000005e-02
vergence_forward_m: -1.2345678900000000e-03
left_camera:
   offset_m: [ 1.1000000000000001e-03, -2.3000000000000000e-03, 3.1415926535000003e-02 ]
   rotation_deg: [ 7.0735400000000004e-01, -5.6588999999999995e-01, 1.7761580000000001e-01 ]
right_camera:
   offset_m: [ -7.0000000000000005e-04, 1.9000000000000000e-03, 2.8799999999999999e-02 ]
   rotation_deg: [ -1.2032113697747030e-01, 8.3079358600344962e-01, -4.4117468528463624e-01 ]
joint_limits_deg:
   pan: [ -180., 180. ]
   tilt: [ -3.4950706536802190e+01, 3.3804791710090318e+01 ]
   left_vergence: [ -30., 5. ]
   right_vergence: [ -5., 30. ]
