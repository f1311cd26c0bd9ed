#include "core/vision/face_model.h"

#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <opencv2/imgcodecs.hpp>

#include "core/util/bounded_text.h"
#include "core/util/check.h"
#include "core/util/file_io.h"
#include "core/util/image_file.h"
#include "core/util/yaml_subset.h"

namespace ag {

namespace {

constexpr const char* kModelName = "activegaze_face_model";
constexpr int kVersion = 1;
constexpr int kMaxPatchSide = 127;
constexpr int kMaxFaceTemplateSide = 256;

bool PatchOk(const cv::Mat& m, int max_side, bool square_odd) {
  if (m.empty() || m.type() != CV_8UC1) return false;
  if (m.cols > max_side || m.rows > max_side || m.cols < 3 || m.rows < 3) return false;
  if (square_odd && (m.cols != m.rows || m.cols % 2 == 0)) return false;
  return true;
}

std::string Dir(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string Stem(const std::string& path) {
  std::string name = path.substr(Dir(path).size());
  const std::size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  return name;
}

void WriteVec3(cv::FileStorage& fs, const char* key, const Eigen::Vector3d& v) {
  fs << key << "[:" << v.x() << v.y() << v.z() << "]";
}

Eigen::Vector3d ReadVec3(const cv::FileNode& node, const std::string& where) {
  THROW_CHECK_MSG(node.isSeq() && node.size() == 3, where << " must be a list of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    THROW_CHECK_MSG(node[i].isReal() || node[i].isInt(), where << " must be a list of 3 numbers");
    v(i) = static_cast<double>(node[i]);
  }
  THROW_CHECK_MSG(v.allFinite(), where << " must be finite");
  return v;
}

std::string ReadString(const cv::FileNode& node, const std::string& where) {
  THROW_CHECK_MSG(!node.empty() && node.isString(), where << " must be a string");
  return static_cast<std::string>(node);
}

// A template file name from the YAML file: a plain .png name beside it, nothing that climbs out.
std::string TemplatePath(const std::string& dir, const std::string& name,
                         const std::string& where) {
  THROW_CHECK_MSG(
      !name.empty() && name.size() <= 200 && name.find('/') == std::string::npos &&
          name.find('\\') == std::string::npos && name[0] != '.' && name.size() > 4 &&
          name.compare(name.size() - 4, 4, ".png") == 0,
      where << " must be a plain .png file name beside the model file, got '" << name << "'");
  return dir + name;
}

cv::Mat DecodeTemplateFile(const std::string& path, const std::string& where) {
  return ReadImageFile(path, where + ": template file", cv::IMREAD_UNCHANGED,
                       kMaxFaceTemplateSide);
}

cv::Mat CheckedTemplate(const cv::Mat& m, const std::string& path, const std::string& where,
                        int max_side, bool square_odd) {
  THROW_CHECK_MSG(PatchOk(m, max_side, square_odd),
                  where << ": " << path << " must be an 8-bit grey image, "
                        << (square_odd ? "square with an odd side, " : "") << "3 to " << max_side
                        << " px (got " << m.cols << "x" << m.rows << ", " << m.channels()
                        << " channel(s))");
  return m;
}

}  // namespace

double FaceModel::OuterEyeDistanceM() const {
  return (features[kLeftEyeOuter].position_m - features[kRightEyeOuter].position_m).norm();
}

std::string FaceModel::Problem() const {
  if (acquisition != "automatic" && acquisition != "manual")
    return "acquisition must be 'automatic' or 'manual'";
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    const FaceFeatureModel& m = features[f];
    const std::string name = FaceFeatureName(f);
    if (!m.position_m.allFinite() || m.position_m.norm() > 0.3)
      return name + ": position must be finite and within 0.3 m of the origin";
    if (!PatchOk(m.patch, kMaxPatchSide, true))
      return name + ": patch must be 8-bit grey, square, odd side 3.." +
             std::to_string(kMaxPatchSide);
    const double u = m.u_axis_m.norm(), v = m.v_axis_m.norm();
    if (!m.u_axis_m.allFinite() || !m.v_axis_m.allFinite() || !(u > 1e-6 && u < 0.05) ||
        !(v > 1e-6 && v < 0.05) ||
        std::abs(m.u_axis_m.normalized().dot(m.v_axis_m.normalized())) > 0.5)
      return name + ": pixel axes must be finite, 1 um..5 cm long and not parallel";
    if (!m.view_m.allFinite() || std::abs(m.view_m.norm() - 1.0) > 1e-3 ||
        std::abs(m.view_m.dot(m.u_axis_m.cross(m.v_axis_m).normalized())) < 0.2)
      return name + ": view must be a unit vector not parallel to the patch";
    if (!m.mask.empty()) {
      if (m.mask.type() != CV_8UC1 || m.mask.size() != m.patch.size())
        return name + ": mask must be 8-bit grey and the patch's size";
      if (cv::countNonZero(m.mask) < m.mask.total() / 4)
        return name + ": mask must leave at least a quarter of the patch";
    }
    if (!face_template_features_px[f].allFinite()) return name + ": face-template point not finite";
  }
  if (!PatchOk(face_template, kMaxFaceTemplateSide, false))
    return "face template must be 8-bit grey, 3.." + std::to_string(kMaxFaceTemplateSide) + " px";
  const double eyes = OuterEyeDistanceM();
  if (!(eyes >= 0.04 && eyes <= 0.16))
    return "outer eye corners must be 4-16 cm apart (got " + std::to_string(eyes * 100) + " cm)";
  // The pose fit needs six distinct points that span a plane: coincident features (two eye
  // corners in one place) or a line of them leave a rotation about that line unmeasured.
  for (int a = 0; a < kNumFaceFeatures; ++a)
    for (int b = a + 1; b < kNumFaceFeatures; ++b)
      if ((features[a].position_m - features[b].position_m).norm() < 0.005)
        return std::string(FaceFeatureName(a)) + " and " + FaceFeatureName(b) +
               " must lie at least 5 mm apart";
  {
    Eigen::Matrix<double, 3, kNumFaceFeatures> centred;
    for (int f = 0; f < kNumFaceFeatures; ++f) centred.col(f) = features[f].position_m;
    centred.colwise() -= centred.rowwise().mean();
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
    // sv(1) / sqrt(6): the RMS spread across the points' main line; a face has ~3 cm.
    if (!(sv(1) / std::sqrt(double(kNumFaceFeatures)) >= 0.005))
      return "the features must not lie on one line (less than 5 mm across it)";
  }
  const double mouth_y =
      0.5 * (features[kMouthRight].position_m.y() + features[kMouthLeft].position_m.y());
  if (!(mouth_y < -0.01)) return "the mouth must lie at least 1 cm below the eyes";
  if (!right_eyeball_m.allFinite() || !left_eyeball_m.allFinite() || right_eyeball_m.norm() > 0.2 ||
      left_eyeball_m.norm() > 0.2)
    return "eyeball centres must be finite and within 0.2 m of the origin";
  for (const auto& outline : eye_opening_m) {
    if (!outline.empty() && (outline.size() < 3 || outline.size() > 16))
      return "an eye opening needs 3 to 16 points";
    for (const auto& p : outline)
      if (!p.allFinite() || p.norm() > 0.2)
        return "eye opening points must be finite and within 0.2 m of the origin";
  }
  for (double a : iris_angle_rad)
    if (!(a == 0.0 || (a >= 0.2 && a <= 1.0)))
      return "iris angles must be 0 (not calibrated) or 0.2-1.0 rad";
  return {};
}

void SaveFaceModel(const FaceModel& model, const std::string& yaml_path) {
  const std::string problem = model.Problem();
  THROW_CHECK_MSG(problem.empty(),
                  yaml_path << ": refusing to save an invalid face model: " << problem);
  const std::string dir = Dir(yaml_path), stem = Stem(yaml_path);
  THROW_CHECK_MSG(!stem.empty(), yaml_path << ": no file name");
  std::vector<std::pair<std::string, std::string>> renames;  // tmp -> final
  auto write_png = [&](const cv::Mat& image, const std::string& name) {
    const std::string final_path = dir + name, tmp = final_path + ".tmp.png";
    bool ok = false;
    try {
      ok = cv::imwrite(tmp, image);
    } catch (const cv::Exception& e) {
      ok = false;
    }
    THROW_CHECK_MSG(ok, final_path << ": cannot write template");
    renames.emplace_back(tmp, final_path);
  };
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "model" << kModelName << "version" << kVersion;
  fs << "acquisition" << model.acquisition;
  WriteVec3(fs, "right_eyeball_m", model.right_eyeball_m);
  WriteVec3(fs, "left_eyeball_m", model.left_eyeball_m);
  for (int e = 0; e < 2; ++e) {
    if (model.eye_opening_m[e].empty()) continue;
    fs << (e == 0 ? "right_eye_opening_m" : "left_eye_opening_m") << "[:";
    for (const auto& p : model.eye_opening_m[e]) fs << p.x() << p.y() << p.z();
    fs << "]";
  }
  for (int e = 0; e < 2; ++e)
    if (model.iris_angle_rad[e] > 0)
      fs << (e == 0 ? "right_iris_angle_rad" : "left_iris_angle_rad") << model.iris_angle_rad[e];
  const std::string face_name = stem + "_face.png";
  write_png(model.face_template, face_name);
  fs << "face_template" << face_name;
  fs << "features"
     << "[";
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    const FaceFeatureModel& m = model.features[f];
    const std::string png = stem + "_" + FaceFeatureName(f) + ".png";
    write_png(m.patch, png);
    fs << "{"
       << "name" << FaceFeatureName(f);
    WriteVec3(fs, "position_m", m.position_m);
    WriteVec3(fs, "u_axis_m", m.u_axis_m);
    WriteVec3(fs, "v_axis_m", m.v_axis_m);
    WriteVec3(fs, "view_m", m.view_m);
    fs << "face_template_px"
       << "[:" << model.face_template_features_px[f].x() << model.face_template_features_px[f].y()
       << "]";
    fs << "patch" << png;
    if (!m.mask.empty()) {
      const std::string mask_png = stem + "_" + FaceFeatureName(f) + "_mask.png";
      write_png(m.mask, mask_png);
      fs << "mask" << mask_png;
    }
    fs << "}";
  }
  fs << "]";
  const std::string text = fs.releaseAndGetString();
  const std::string tmp = yaml_path + ".tmp";
  WriteTextFile(tmp, text, "face model", yaml_path);
  renames.emplace_back(tmp, yaml_path);
  for (const auto& rename : renames) {  // no structured binding: clang 14 cannot capture one
    const std::string &from = rename.first, &to = rename.second;
    THROW_CHECK_MSG(std::rename(from.c_str(), to.c_str()) == 0, to << ": cannot replace file");
  }
}

FaceModel LoadFaceModel(const std::string& yaml_path) {
  const std::string text = ReadBoundedText(yaml_path, "face model file");
  const std::string dir = Dir(yaml_path);
  return FaceModelFromYaml(text, yaml_path, [&](const std::string& name, const std::string& where) {
    return DecodeTemplateFile(dir + name, where);
  });
}

FaceModel FaceModelFromYaml(const std::string& text, const std::string& yaml_path,
                            const TemplateLoader& load) {
  CheckStructure(text, yaml_path, "face model file");
  CheckYamlSubset(text, yaml_path, "face model file");
  FaceModel model;
  const auto read_template = [&](const cv::FileNode& node, const std::string& where, int max_side,
                                 bool square_odd) {
    const std::string name = ReadString(node, where);
    const std::string shown = TemplatePath("", name, where);
    return CheckedTemplate(load(name, where), shown, where, max_side, square_odd);
  };
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    THROW_CHECK_MSG(fs.isOpened(), yaml_path << ": cannot open face model file");
    const cv::FileNode root = fs.root();
    THROW_CHECK_MSG(!root["model"].empty() && root["model"].isString() &&
                        static_cast<std::string>(root["model"]) == kModelName,
                    yaml_path << ": field 'model' must be '" << kModelName << "'");
    THROW_CHECK_MSG(root["version"].isInt() && static_cast<int>(root["version"]) == kVersion,
                    yaml_path << ": field 'version' must be " << kVersion);
    model.acquisition = ReadString(root["acquisition"], yaml_path + ": field 'acquisition'");
    model.right_eyeball_m =
        ReadVec3(root["right_eyeball_m"], yaml_path + ": field 'right_eyeball_m'");
    model.left_eyeball_m = ReadVec3(root["left_eyeball_m"], yaml_path + ": field 'left_eyeball_m'");
    for (int e = 0; e < 2; ++e) {
      const char* key = e == 0 ? "right_eye_opening_m" : "left_eye_opening_m";
      const cv::FileNode node = root[key];
      if (node.empty()) continue;
      const std::string where = yaml_path + ": field '" + key + "'";
      THROW_CHECK_MSG(node.isSeq() && node.size() % 3 == 0 && node.size() >= 9 && node.size() <= 48,
                      where << " must list 3 to 16 points as x, y, z numbers");
      for (std::size_t i = 0; i < node.size(); i += 3) {
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k) {
          const cv::FileNode v = node[static_cast<int>(i) + k];
          THROW_CHECK_MSG(v.isReal() || v.isInt(), where << " must hold numbers");
          p(k) = static_cast<double>(v);
        }
        model.eye_opening_m[e].push_back(p);
      }
    }
    for (int e = 0; e < 2; ++e) {
      const char* key = e == 0 ? "right_iris_angle_rad" : "left_iris_angle_rad";
      const cv::FileNode node = root[key];
      if (node.empty()) continue;
      THROW_CHECK_MSG(node.isReal() || node.isInt(),
                      yaml_path << ": field '" << key << "' must be a number");
      model.iris_angle_rad[e] = static_cast<double>(node);
    }
    const std::string face_where = yaml_path + ": field 'face_template'";
    model.face_template =
        read_template(root["face_template"], face_where, kMaxFaceTemplateSide, false);
    const cv::FileNode features = root["features"];
    THROW_CHECK_MSG(
        features.isSeq() && features.size() == kNumFaceFeatures,
        yaml_path << ": field 'features' must list " << kNumFaceFeatures << " features");
    std::array<bool, kNumFaceFeatures> seen{};
    for (int i = 0; i < kNumFaceFeatures; ++i) {
      const cv::FileNode node = features[i];
      const std::string where = yaml_path + ": features[" + std::to_string(i) + "]";
      THROW_CHECK_MSG(node.isMap(), where << " must be a map");
      const std::string name = ReadString(node["name"], where + ".name");
      const int f = FaceFeatureFromName(name.c_str());
      THROW_CHECK_MSG(f >= 0, where << ".name: unknown feature '" << name << "'");
      THROW_CHECK_MSG(!seen[f], where << ".name: feature '" << name << "' listed twice");
      seen[f] = true;
      FaceFeatureModel& m = model.features[f];
      m.position_m = ReadVec3(node["position_m"], where + ".position_m");
      m.u_axis_m = ReadVec3(node["u_axis_m"], where + ".u_axis_m");
      m.v_axis_m = ReadVec3(node["v_axis_m"], where + ".v_axis_m");
      m.view_m = ReadVec3(node["view_m"], where + ".view_m");
      const cv::FileNode px = node["face_template_px"];
      THROW_CHECK_MSG(px.isSeq() && px.size() == 2 && (px[0].isReal() || px[0].isInt()) &&
                          (px[1].isReal() || px[1].isInt()),
                      where << ".face_template_px must be a list of 2 numbers");
      model.face_template_features_px[f] =
          Eigen::Vector2d(static_cast<double>(px[0]), static_cast<double>(px[1]));
      const std::string patch_where = where + ".patch";
      m.patch = read_template(node["patch"], patch_where, kMaxPatchSide, true);
      if (!node["mask"].empty()) {
        const std::string mask_where = where + ".mask";
        m.mask = read_template(node["mask"], mask_where, kMaxPatchSide, true);
      }
    }
  } catch (const cv::Exception& e) {
    THROW_CHECK_MSG(false, yaml_path << ": cannot parse face model file: " << e.err);
  } catch (const std::length_error& e) {  // OpenCV's parser on some malformed input
    THROW_CHECK_MSG(false, yaml_path << ": cannot parse face model file: " << e.what());
  }
  const std::string problem = model.Problem();
  THROW_CHECK_MSG(problem.empty(), yaml_path << ": " << problem);
  return model;
}

}  // namespace ag
