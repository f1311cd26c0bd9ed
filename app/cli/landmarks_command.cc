// `activegaze-cli landmarks --image FILE [--upsample N]`: runs dlib's face detector and 68-landmark
// predictor on an image and prints one JSON object per face (box, score, the 68 points, and the six
// features ActiveGaze's face model uses).
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "core/vision/face_landmarks.h"

namespace ag::cli {

const char kLandmarksUsage[] =
    "landmarks options:\n"
    "  --image FILE           image to search (PNG, JPEG, ...)\n"
    "  --upsample N           double the image N times before detection (0..3, default 0)\n";

int LandmarksCommand(const std::vector<std::string>& args) {
  const CommandLine cl(args, {"image", "upsample"}, {});
  const auto path = cl.Value("image");
  if (!path) throw std::invalid_argument("landmarks needs --image FILE");
  const cv::Mat image = cv::imread(*path, cv::IMREAD_COLOR);
  if (image.empty()) throw std::runtime_error(*path + ": cannot read image");
  const double upsample = cl.Number("upsample", 0);
  if (upsample != static_cast<int>(upsample) || upsample < 0 || upsample > 3)
    throw std::invalid_argument("--upsample must be 0..3");
  const FaceLandmarkDetector detector;
  const auto faces = detector.Detect(image, static_cast<int>(upsample));
  const int features[6] = {36, 39, 42, 45, 48, 54};
  for (const auto& f : faces) {
    std::printf("{\"box\":[%d,%d,%d,%d],\"score\":%.4f,\"features\":{", f.box.x, f.box.y,
                f.box.width, f.box.height, f.score);
    const char* names[6] = {"eye_a_outer", "eye_a_inner", "eye_b_inner",
                            "eye_b_outer", "mouth_a",     "mouth_b"};
    for (int i = 0; i < 6; ++i)
      std::printf("%s\"%s\":[%.2f,%.2f]", i ? "," : "", names[i], f.landmarks[features[i]].x(),
                  f.landmarks[features[i]].y());
    std::printf("},\"landmarks\":[");
    for (int i = 0; i < 68; ++i)
      std::printf("%s[%.2f,%.2f]", i ? "," : "", f.landmarks[i].x(), f.landmarks[i].y());
    std::printf("]}\n");
  }
  std::fprintf(stderr, "%zu face(s) in %s\n", faces.size(), path->c_str());
  return faces.empty() ? 1 : 0;
}

}  // namespace ag::cli
