%YAML:1.0
---
model: activegaze_zoom_camera
version: 1
image_width: 320
image_height: 240
zoom_centre_x: 160.
zoom_centre_y: 120.
zoom_min: 1.
zoom_max: 9.5000000000000000e+00
fx_intercept_px: 0.
fx_slope_px: 2.7712812921102039e+02
fy_intercept_px: 0.
fy_slope_px: 2.7712812921102039e+02
k1_zoom: []
k1: []
