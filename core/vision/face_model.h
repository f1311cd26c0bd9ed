// The 3-D facial model of the stereo face-tracking paper (section 3.1): six feature templates with
// their 3-D coordinates in a head (model) frame, plus a low-resolution template of the whole face
// for finding the face again; and, for eye gaze, the two eyeball centres.
//
// Model frame: origin at the mean of the four eye corners, x toward the person's LEFT (from the
// right eye's corners to the left eye's), y up (from the mouth toward the eyes, made orthogonal to
// x), z = x cross y, out of the face. This is the simulator's head frame up to the origin.
//
// Files: one OpenCV FileStorage YAML file plus one grey PNG per template beside it (file formats in
// docs/file_formats.md). Saving writes every file to a temporary name first and renames them only
// when all are written, so a failed save leaves a previously saved model intact. Loading validates
// every field and template and throws CheckError naming the file and the field. Values only;
// thread-safe to share.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/vision/face_features.h"

namespace ag {

struct FaceFeatureModel {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // in the model frame
  cv::Mat patch;  // CV_8UC1, square, odd side; the feature's centre at its centre pixel
  // CV_8UC1 like `patch`, 255 = correlate, 0 = leave out (the eyeball behind an eye corner: it
  // moves with the gaze and lies deeper than the corner); empty = the whole patch.
  cv::Mat mask;
  // The model-frame displacement of one patch pixel along the patch's columns (u) and rows (v):
  // the patch's footprint on the face, so the tracker can warp it into any view.
  Eigen::Vector3d u_axis_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_axis_m = Eigen::Vector3d::Zero();
  // Unit direction from the feature toward the camera the patch was cut from (model frame): the
  // patch's pixel rays, along which the tracker re-projects the footprint onto a re-tilted plane.
  Eigen::Vector3d view_m = Eigen::Vector3d::UnitZ();
};

struct FaceModel {
  std::string acquisition = "automatic";  // "automatic" (dlib) or "manual" (clicked)
  std::array<FaceFeatureModel, kNumFaceFeatures> features;
  // The whole face in low resolution (grey), and where the six features lie in it (px).
  cv::Mat face_template;
  std::array<Eigen::Vector2d, kNumFaceFeatures> face_template_features_px;
  // Eyeball centres in the model frame (the person's right and left eye), m.
  Eigen::Vector3d right_eyeball_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d left_eyeball_m = Eigen::Vector3d::Zero();
  // The outlines of the eye openings (the person's right, left eye; model frame, on the plane of
  // that eye's corners): where the eyeball shows between the lids. Empty: not known.
  std::array<std::vector<Eigen::Vector3d>, 2> eye_opening_m;
  // The iris' half-angle seen from each eyeball centre (the person's right, left eye), rad, as
  // calibrated (eye_gaze.h); 0: not calibrated (the gaze options' default is used).
  std::array<double, 2> iris_angle_rad = {0.0, 0.0};

  // Sizes, finiteness, a face-like shape (outer eye corners 4-16 cm apart, mouth below the eyes).
  // Returns an empty string when valid, else what is wrong.
  std::string Problem() const;
  bool Check() const { return Problem().empty(); }
  double OuterEyeDistanceM() const;
};

// `yaml_path` names the YAML file (e.g. models/alice.yml); templates are written beside it as
// <stem>_<feature>.png, <stem>_<feature>_mask.png (when there is a mask) and <stem>_face.png.
// Throws CheckError if the model is invalid or a file cannot be written.
void SaveFaceModel(const FaceModel& model, const std::string& yaml_path);
// Throws CheckError naming the file and field on a missing, corrupt or hostile file (template
// names must be plain file names beside the YAML file).
FaceModel LoadFaceModel(const std::string& yaml_path);
// The same from the YAML file's text (`yaml_path` names it in errors); `load` decodes a template
// given its plain file name (already checked: no path, a .png name) and where it is referenced.
using TemplateLoader =
    std::function<cv::Mat(const std::string& file_name, const std::string& where)>;
FaceModel FaceModelFromYaml(const std::string& text, const std::string& yaml_path,
                            const TemplateLoader& load);

}  // namespace ag
