// `activegaze-cli attend (--images DIR | --video FILE) --out TRACK.csv [--chart CHART.yml]
//  [--scale S] [--max-frames N]`: the single-camera attention pipeline (Bayesian flow, skin
// colour, particle filter; a fixed camera, so no ego-motion) on a real image sequence or video.
// One CSV row per frame: frame, x, y (the centroid, px of the input), p_o, present (0/1).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/frame_reader.h"
#include "app/cli/resources.h"
#include "core/util/file_io.h"
#include "core/vision/attention_tracker.h"

namespace ag::cli {

const char kAttendUsage[] =
    "attend options:\n"
    "  --images DIR | --video FILE   the frames (DIR: .png/.jpg files in name order)\n"
    "  --out TRACK.csv        frame,x,y,p_o,present per frame\n"
    "  --chart CHART.yml      skin chart (default resources/skin/skin_chart.yml)\n"
    "  --scale S              process at S times the input size (default 1; x, y stay input px)\n"
    "  --max-frames N         stop after N frames\n"
    "  --overlay DIR          also write every frame with the particles and centroid drawn\n";

int AttendCommand(const std::vector<std::string>& args) {
  const CommandLine cl(args, {"images", "video", "out", "chart", "scale", "max-frames", "overlay"},
                       {});
  const auto images = cl.Value("images"), video = cl.Value("video"), out_path = cl.Value("out");
  if (images.has_value() == video.has_value() || !out_path)
    throw std::invalid_argument("attend needs (--images DIR | --video FILE) --out TRACK.csv");
  const double scale = cl.Number("scale", 1.0);
  if (!(scale > 0.05 && scale <= 4.0)) throw std::invalid_argument("--scale must be in (0.05, 4]");
  const double max_frames = cl.Number("max-frames", 1e12);
  const SkinChart chart =
      SkinChart::Load(cl.Value("chart").value_or(ResourceDir() + "/skin/skin_chart.yml"));
  FrameReader reader(images, video);
  std::vector<std::string> inputs = reader.Inputs();
  if (const auto v = cl.Value("chart")) inputs.push_back(*v);
  CheckOutputPath(*out_path, "--out", inputs);
  if (const auto dir = cl.Value("overlay"))
    for (const auto& input : reader.Inputs())
      if (std::filesystem::path(input).parent_path() == std::filesystem::path(*dir))
        throw std::invalid_argument("--overlay " + *dir + ": the input images' folder");
  AtomicOutputFile file(*out_path, "attention track");
  std::ostream& out = file.Stream();
  out << "frame,x,y,p_o,present\n";
  std::unique_ptr<AttentionTracker> tracker;
  cv::Mat frame, small;
  long n = 0, present = 0;
  while (n < max_frames && reader.Next(&frame)) {
    cv::resize(frame, small, cv::Size(), scale, scale,
               scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    if (!tracker) tracker = std::make_unique<AttentionTracker>(small.cols, small.rows, chart);
    const AttentionEstimate e = tracker->Process(small);
    char row[160];
    std::snprintf(row, sizeof(row), "%ld,%.2f,%.2f,%.4f,%d\n", n, e.centroid_px.x() / scale,
                  e.centroid_px.y() / scale, e.p_o, e.present ? 1 : 0);
    out << row;
    if (const auto dir = cl.Value("overlay")) {
      if (n == 0) std::filesystem::create_directories(*dir);
      cv::Mat shown = frame.clone();
      for (const AttentionParticle& p : tracker->Filter().Particles())
        cv::circle(shown, cv::Point2d(p.position_px.x() / scale, p.position_px.y() / scale), 2,
                   cv::Scalar(0, 255, 255), cv::FILLED);
      cv::circle(shown, cv::Point2d(e.centroid_px.x() / scale, e.centroid_px.y() / scale), 14,
                 e.present ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 0, 0), 3);
      cv::putText(shown, cv::format("%ld  p_o %.2f", n, e.p_o), cv::Point(10, 30),
                  cv::FONT_HERSHEY_SIMPLEX, 0.9, cv::Scalar(0, 255, 255), 2);
      cv::imwrite(cv::format("%s/attend_%05ld.png", dir->c_str(), n), shown);
    }
    present += e.present;
    ++n;
  }
  if (n == 0) throw std::runtime_error("no frames read");
  file.Commit();
  std::fprintf(stderr, "attend: %ld frames, a person present in %ld (%.0f%%) -> %s\n", n, present,
               100.0 * present / n, out_path->c_str());
  return 0;
}

}  // namespace ag::cli
