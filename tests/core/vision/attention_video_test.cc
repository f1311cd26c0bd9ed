// The attention pipeline on real video: OpenCV's vtest.avi (a fixed camera over a campus path,
// people walking, 795 frames). Ground truth for "on a person" comes from an independent method:
// OpenCV's MOG2 background subtraction, whose foreground in this clip is the walking people. The
// filter must report presence while people move and put its centroid on the foreground.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>
#include <opencv2/videoio.hpp>

#include "core/vision/attention_tracker.h"

namespace ag {
namespace {

TEST(AttentionVideoTest, FindsAndStaysOnThePeopleInVtest) {
  // vtest.avi at half size, 384x288 (tests/data/CREDITS.md), the size this test always ran at.
  cv::VideoCapture video(std::string(AG_TEST_DATA_DIR) + "/video/vtest_384x288.avi");
  ASSERT_TRUE(video.isOpened());
  const SkinChart chart = SkinChart::Load(std::string(AG_RESOURCE_DIR) + "/skin/skin_chart.yml");
  std::unique_ptr<AttentionTracker> tracker;
  cv::Ptr<cv::BackgroundSubtractorMOG2> mog = cv::createBackgroundSubtractorMOG2(200, 16, false);
  cv::Mat frame, small, foreground;
  int frames = 0, judged = 0, present = 0, on_person = 0, centre_on = 0;
  const cv::Mat dilate = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(15, 15));
  while (video.read(frame)) {
    small = frame;
    if (!tracker) tracker = std::make_unique<AttentionTracker>(small.cols, small.rows, chart);
    const AttentionEstimate e = tracker->Process(small);
    mog->apply(small, foreground);
    ++frames;
    if (frames <= 60) continue;  // MOG2 needs a background first; the filter a few frames
    ++judged;
    if (!e.present) continue;
    ++present;
    // On a person: the centroid within 7 px (a head's width at this scale) of the foreground.
    cv::Mat near;
    cv::morphologyEx(foreground, near, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
    cv::dilate(near, near, dilate);
    const cv::Point c(std::clamp(static_cast<int>(e.centroid_px.x()), 0, small.cols - 1),
                      std::clamp(static_cast<int>(e.centroid_px.y()), 0, small.rows - 1));
    on_person += near.at<uchar>(c) > 0;
    // The control: the same test for a point that ignores the images (the image centre).
    centre_on += near.at<uchar>(small.rows / 2, small.cols / 2) > 0;
  }
  const double presence = double(present) / judged, on = double(on_person) / present;
  const double control = double(centre_on) / present;
  std::printf(
      "vtest: %d frames, present in %.1f%% of %d judged, on a moving person in %.1f%% "
      "(the image centre: %.1f%%)\n",
      frames, 100 * presence, judged, 100 * on, 100 * control);
  RecordProperty("presence", std::to_string(presence));
  RecordProperty("on_person", std::to_string(on));
  EXPECT_EQ(frames, 795);
  // Measured 81.1% and 99.5% (the centre point: 14.8%) on the half-size copy in tests/data; 82.9%
  // and 99.7% (14.0%) on the original resized in the test, the same frames encoded once less.
  // Before the forward-backward check and
  // the explained-change test, 90.3% and 97.9%: p_o now stays under 0.1 more often when the only
  // movers are small and far, in exchange for fewer centroids off the people. The bounds leave a
  // few points for other builds' video decoding; the control shows the criterion is not met by
  // chance.
  EXPECT_GT(presence, 0.77);  // people walk through the whole clip
  EXPECT_GT(on, 0.90);
  EXPECT_LT(control, 0.5);
}

}  // namespace
}  // namespace ag
