%YAML:1.0
---
# model: required, identifies the format
model: activegaze_head_kinematics
baseline_m: 0.3                    # between the two vergence axes, 0.01-2 m
tilt_above_pan_m: 0.1              # tilt axis above the base origin, along base y, |x| <= 0.5 m
vergence_forward_m: 0.0            # vergence axes ahead of the tilt axis, |x| <= 0.5 m
left_camera:
   offset_m: [ 0., 0., 0.03 ]      # optical centre in the vergence frame (x left, y up, z
                                   # forward), each |x| <= 0.5 m
   rotation_deg: [ 0., 0., 0. ]    # mounting rotation on the vergence joint: a rotation vector
                                   # (axis times angle), degrees, |r| <= 30
right_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0., 0. ]
# optional; absent: the defaults below
joint_limits_deg:
   pan: [ -90., 90. ]              # min, max: within +-180, min < max
   tilt: [ -45., 45. ]
   left_vergence: [ -45., 10. ]
   right_vergence: [ -10., 45. ]
