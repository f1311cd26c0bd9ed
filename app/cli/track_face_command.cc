// `activegaze-cli track-face (--images DIR | --video FILE) --out TRACK.csv [--camera FILE.yml]
//  [--model MODEL.yml] [--max-frames N]`: monocular face tracking (core/vision/mono_face_tracker.h)
// on an image sequence or a video. One CSV row per frame (docs/file_formats.md): frame, state,
// the face box, the six feature points, the head rotation and a confidence.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/frame_reader.h"
#include "core/geometry/camera_io.h"
#include "core/util/file_io.h"
#include "core/vision/face_model.h"
#include "core/vision/mono_face_tracker.h"

namespace ag::cli {

const char kTrackFaceUsage[] =
    "track-face options:\n"
    "  --images DIR | --video FILE   the frames (DIR: .png/.jpg files in name order)\n"
    "  --out TRACK.csv        one row per frame: state, face box, six features, yaw/pitch/roll\n"
    "  --camera FILE.yml      intrinsics (ActiveGaze or OpenCV YAML; default: 60 deg wide)\n"
    "  --model MODEL.yml      a saved face model's 3-D features (default: an average face)\n"
    "  --max-frames N         stop after N frames\n";

int TrackFaceCommand(const std::vector<std::string>& args) {
  const CommandLine cl(args, {"images", "video", "out", "camera", "model", "max-frames"}, {});
  const auto images = cl.Value("images"), video = cl.Value("video"), out_path = cl.Value("out");
  if (images.has_value() == video.has_value() || !out_path)
    throw std::invalid_argument("track-face needs (--images DIR | --video FILE) --out TRACK.csv");
  const double max_frames = cl.Number("max-frames", 1e12);
  std::array<Eigen::Vector3d, kNumFaceFeatures> points = GenericFaceModelPoints();
  if (const auto model_path = cl.Value("model")) {
    const FaceModel model = LoadFaceModel(*model_path);
    for (int f = 0; f < kNumFaceFeatures; ++f) points[f] = model.features[f].position_m;
  }
  FrameReader reader(images, video);
  std::vector<std::string> inputs = reader.Inputs();
  for (const char* option : {"camera", "model"})
    if (const auto v = cl.Value(option)) inputs.push_back(*v);
  CheckOutputPath(*out_path, "--out", inputs);
  AtomicOutputFile file(*out_path, "face track");
  std::ostream& out = file.Stream();
  out << "frame,state,face_x,face_y,face_w,face_h";
  for (int f = 0; f < kNumFaceFeatures; ++f)
    out << "," << FaceFeatureName(f) << "_x," << FaceFeatureName(f) << "_y";
  out << ",yaw_deg,pitch_deg,roll_deg,confidence\n";
  out << std::setprecision(6);
  const FaceLandmarkDetector detector;
  std::unique_ptr<MonoFaceTracker> tracker;
  cv::Mat frame;
  long n = 0, tracked = 0;
  while (n < max_frames && reader.Next(&frame)) {
    if (!tracker) {
      CameraIntrinsics k;
      if (const auto camera = cl.Value("camera")) {
        const ZoomCameraModel m = ReadZoomCameraYaml(*camera);
        k = m.AtZoom(m.zoom_min);
        // Another resolution of the same camera is scaled; another shape is another camera.
        if (std::abs(double(frame.cols) * k.height - double(frame.rows) * k.width) >
            0.01 * double(k.width) * k.height)
          throw std::runtime_error(*camera + ": a " + std::to_string(k.width) + "x" +
                                   std::to_string(k.height) + " camera, but the frames are " +
                                   std::to_string(frame.cols) + "x" + std::to_string(frame.rows));
        if (k.width != frame.cols || k.height != frame.rows)
          k = m.Scaled(static_cast<double>(frame.cols) / k.width).AtZoom(m.zoom_min);
      } else {
        k.width = frame.cols;
        k.height = frame.rows;
        k.fx = k.fy = frame.cols / (2.0 * std::tan(30.0 * M_PI / 180.0));
        k.cx = (frame.cols - 1) / 2.0;
        k.cy = (frame.rows - 1) / 2.0;
      }
      tracker = std::make_unique<MonoFaceTracker>(k, points, &detector);
    }
    const MonoFaceResult r = tracker->Process(frame);
    out << n << "," << FaceTrackStateName(r.state);
    if (r.pose_valid) {
      ++tracked;
      out << "," << r.face_box.x << "," << r.face_box.y << "," << r.face_box.width << ","
          << r.face_box.height;
      for (const auto& p : r.px) out << "," << p.x() << "," << p.y();
      out << "," << r.yaw_deg << "," << r.pitch_deg << "," << r.roll_deg << "," << r.confidence;
    } else {
      for (int i = 0; i < 4 + 2 * kNumFaceFeatures + 3; ++i) out << ",";
      out << "," << 0.0;
    }
    out << "\n";
    ++n;
  }
  if (n == 0) throw std::runtime_error("no frames read");
  file.Commit();
  std::fprintf(stderr, "track-face: %ld frames, face tracked on %ld (%.1f%%)\n", n, tracked,
               100.0 * tracked / n);
  return 0;
}

}  // namespace ag::cli
