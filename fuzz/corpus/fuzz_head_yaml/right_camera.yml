%YAML:1.0
---
name: "unlike cameras"
calibration:
  camera: "left_camera.yml"
  right_camera: "right_camera.yml"
  kinematics: "head_kinematics.yml"
