// Reading and writing a head geometry (HeadGeometry: the kinematic chain's offsets, each camera's
// mounting rotation and the joint limits) as OpenCV FileStorage YAML, model
// activegaze_head_kinematics (docs/file_formats.md). What the kinematic calibration writes and
// what `run --kinematics`, the head file's calibration.kinematics and the live session read.
// Lengths in metres, angles in degrees in the file (radians in HeadGeometry). Every field is
// checked with a physical range and unknown fields are refused; errors throw CheckError naming the
// file and the field ("head.yml: field 'left_camera.offset_m' ..."). The text passes the
// project's guards (CheckStructure, CheckYamlSubset) before OpenCV's parser sees it. Writes are
// atomic. Thread-safe (no state).
#pragma once

#include <string>

#include "core/geometry/head_kinematics.h"

namespace ag {

std::string HeadGeometryToYamlString(const HeadGeometry& geometry);
HeadGeometry HeadGeometryFromYamlString(const std::string& yaml,
                                        const std::string& origin = "<memory>");
// Writes `path`.tmp and renames it over `path`: a failed write never destroys a saved file.
void WriteHeadGeometryYaml(const std::string& path, const HeadGeometry& geometry);
HeadGeometry ReadHeadGeometryYaml(const std::string& path);

}  // namespace ag
