// Reading and writing camera models as OpenCV FileStorage YAML.
//
// ActiveGaze's own format (model: activegaze_zoom_camera) stores a ZoomCameraModel; see
// docs/file_formats.md. ReadZoomCameraYaml also imports a plain OpenCV calibration file
// (camera_matrix + distortion_coefficients + image_width/height, as written by OpenCV's calibration
// sample) as a fixed-zoom camera; its k1 is kept and higher distortion terms are reported as
// dropped. Errors (missing file, YAML syntax, missing or out-of-range field) throw CheckError
// naming the file and the field.
#pragma once

#include <string>

#include "core/geometry/camera_model.h"

namespace ag {

void WriteZoomCameraYaml(const std::string& path, const ZoomCameraModel& model);
ZoomCameraModel ReadZoomCameraYaml(const std::string& path);

// The same, on YAML text in memory (used by tests and by files embedded in larger documents).
std::string ZoomCameraToYamlString(const ZoomCameraModel& model);
ZoomCameraModel ZoomCameraFromYamlString(const std::string& yaml,
                                         const std::string& origin = "<memory>");

}  // namespace ag
