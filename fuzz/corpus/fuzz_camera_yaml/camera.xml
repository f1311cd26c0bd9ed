<?xml version="1.0"?>
<opencv_storage>
<model>activegaze_zoom_camera</model>
<version>1</version>
<image_width>320</image_width>
<image_height>240</image_height>
<zoom_centre_x>160.</zoom_centre_x>
<zoom_centre_y>120.</zoom_centre_y>
<zoom_min>1.</zoom_min>
<zoom_max>9.5</zoom_max>
<fx_intercept_px>0.</fx_intercept_px>
<fx_slope_px>277.1</fx_slope_px>
<fy_intercept_px>0.</fy_intercept_px>
<fy_slope_px>277.1</fy_slope_px>
<k1_zoom>1. 9.5</k1_zoom>
<k1>-0.1 0.</k1>
<camera_matrix type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>f</dt>
  <data>300. 0. 160. 0. 300. 120. 0. 0. 1.</data></camera_matrix>
</opencv_storage>
