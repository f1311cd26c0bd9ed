%YAML:1.0
---
model: activegaze_zoom_camera
version: 1
image_width: 640
image_height: 480
zoom_centre_x: 321.5
zoom_centre_y: 238.25
zoom_min: 1
zoom_max: 4
fx_intercept_px: 10.
fx_slope_px: 500.
fy_intercept_px: 12.
fy_slope_px: 501.
k1_zoom: [ 1., 2., 4. ]
k1: [ -0.1, -0.05, 0.01 ]
