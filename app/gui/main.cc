// `activegaze [--scenario FILE] [--recording DIR] [--head HEAD.yml] [--screenshot OUT.png]
//  [--quit-after SECONDS] [--language xx] [--speed X] [--layer images|skin|motion]
//  [--plot steady|attention]
//  [--gaze-source simulated|vision] [--camera CAMERA.yml] [--right-camera CAMERA.yml]
//  [--kinematics HEAD_KINEMATICS.yml]`:
//  the operator GUI. --camera and --kinematics are what the engine believes in a scenario or a
//  replay (as `activegaze-cli run`; File > Engine camera file...). With --scenario (or --recording)
//  the run starts as soon as it is loaded;
// without, the first shipped scenario (look_at_cup) is loaded, paused. --screenshot grabs the
// whole window, every view rendered, just before quitting.
#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QScreen>
#include <QSettings>
#include <QStringList>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>
#include <exception>
#include <optional>

#include "app/gui/main_window.h"
#include "core/pipeline/engine_calibration.h"
#include "core/sim/scenario.h"
#include "core/sim/stereo_rig.h"
#include "core/util/allocator.h"
#include "core/util/file_io.h"
#include "core/util/resource_dir.h"
#include "core/util/strict_number.h"
#include "widgets/language.h"

namespace {

// $AG_RESOURCE_DIR, the installed share/activegaze/resources, or the source tree's
// (core/util/resource_dir.h).
QString ResourceDir() { return QString::fromStdString(ag::FindResourceDir(AG_RESOURCE_DIR)); }

}  // namespace

int main(int argc, char** argv) {
  ag::ConfigureAllocatorForImages();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("ActiveGaze");
  QApplication::setApplicationName("activegaze");
  QApplication::setApplicationVersion(AG_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
      "main", "ActiveGaze: the operator GUI for an active stereo head"));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption scenario(
      "scenario", QCoreApplication::translate("main", "Run this scenario (JSON)."), "FILE");
  const QCommandLineOption recording(
      "recording", QCoreApplication::translate("main", "Replay this recording."), "DIR");
  const QCommandLineOption head(
      "head",
      QCoreApplication::translate(
          "main", "A live session on this head file (its cameras, motors and zoom)."),
      "HEAD.yml");
  const QCommandLineOption screenshot(
      "screenshot", QCoreApplication::translate("main", "Save the window here before quitting."),
      "OUT.png");
  const QCommandLineOption quit_after(
      "quit-after", QCoreApplication::translate("main", "Quit after this many seconds."),
      "SECONDS");
  const QCommandLineOption language(
      "language", QCoreApplication::translate("main", "User interface language: en, de, ja, sv."),
      "xx");
  const QCommandLineOption speed(
      "speed",
      QCoreApplication::translate("main", "Simulation speed (1 = real time, 0 = fastest)."), "X",
      "1");
  const QCommandLineOption layer(
      "layer",
      QCoreApplication::translate("main", "What the stereo view shows: images, skin or motion."),
      "LAYER", "images");
  const QCommandLineOption plot(
      "plot", QCoreApplication::translate("main", "The plot tab shown: steady or attention."),
      "PLOT", "steady");
  const QCommandLineOption gaze_source(
      "gaze-source",
      QCoreApplication::translate(
          "main",
          "Where a scenario's gaze comes from: simulated (the sensor) or vision (the images)."),
      "SOURCE", "simulated");
  const QCommandLineOption camera(
      "camera",
      QCoreApplication::translate(
          "main", "The camera model the engine works with in the scenario or replay (YAML)."),
      "CAMERA.yml");
  const QCommandLineOption right_camera(
      "right-camera",
      QCoreApplication::translate(
          "main", "The right camera's own model, when it differs from --camera's (YAML)."),
      "CAMERA.yml");
  const QCommandLineOption kinematics(
      "kinematics",
      QCoreApplication::translate(
          "main", "The head geometry the engine works with in the scenario or replay (YAML)."),
      "HEAD_KINEMATICS.yml");
  const QCommandLineOption ros2(
      "ros2", QCoreApplication::translate(
                  "main",
                  "Publish on ROS 2 topics and take look_at, stop and resume commands "
                  "(docs/ros2.md; Run > Publish on ROS 2)."));
  const QCommandLineOption ros2_domain(
      "ros2-domain",
      QCoreApplication::translate("main",
                                  "The ROS 2 domain id, 0-232 (default: ROS_DOMAIN_ID, else 0)."),
      "N");
  const QCommandLineOption ros2_loopback(
      "ros2-loopback",
      QCoreApplication::translate(
          "main", "Keep every DDS packet on this machine (loopback, no multicast)."));
  const QCommandLineOption ros2_images(
      "ros2-images",
      QCoreApplication::translate("main", "Also publish the stereo images, at most HZ a second."),
      "HZ");
  parser.addOptions({scenario, recording, head, screenshot, quit_after, language, speed, layer,
                     plot, gaze_source, camera, right_camera, kinematics, ros2, ros2_domain,
                     ros2_loopback, ros2_images});
  parser.process(app);

  auto fail = [](const QString& message) {
    std::fprintf(stderr, "activegaze: %s\n", message.toLocal8Bit().constData());
    return 2;
  };
  // Strict numbers (no nan, inf, hex or junk), within what a timer and the pacing can hold.
  const auto number = [&](const QCommandLineOption& option) {
    return ag::ParseStrictDouble(parser.value(option).toStdString());
  };
  const std::optional<double> quit_value = parser.isSet(quit_after) ? number(quit_after) : -1.0;
  if (!quit_value || (parser.isSet(quit_after) && !(*quit_value >= 0 && *quit_value <= 1e6)))
    return fail(QCoreApplication::translate(
        "main", "--quit-after needs a number of seconds from 0 to 1000000"));
  const double quit_s = *quit_value;
  const std::optional<double> speed_value = number(speed);
  if (!speed_value || !(*speed_value >= 0 && *speed_value <= 100))
    return fail(QCoreApplication::translate("main", "--speed needs a number from 0 to 100"));
  const double speed_x = *speed_value;
  if (parser.isSet(screenshot)) {
    try {
      ag::CheckOutputPath(parser.value(screenshot).toStdString(), "--screenshot");
    } catch (const std::exception& e) {
      return fail(QString::fromStdString(e.what()));
    }
  }
  // A file, or a shipped scenario's name (look_at_cup).
  const QString scenario_file = QString::fromStdString(
      ag::ScenarioFile(parser.value(scenario).toStdString(), ResourceDir().toStdString()));
  if (parser.isSet(scenario) && !QFileInfo::exists(scenario_file))
    return fail(QCoreApplication::translate("main", "no such scenario file: %1")
                    .arg(parser.value(scenario)));

  const QStringList layers{"images", "skin", "motion"}, plots{"steady", "attention"};
  if (!layers.contains(parser.value(layer)))
    return fail(QCoreApplication::translate("main", "--layer must be images, skin or motion"));
  if (!plots.contains(parser.value(plot)))
    return fail(QCoreApplication::translate("main", "--plot must be steady or attention"));
  const QStringList gaze_sources{"simulated", "vision"};
  if (!gaze_sources.contains(parser.value(gaze_source)))
    return fail(QCoreApplication::translate("main", "--gaze-source must be simulated or vision"));

  // The engine's files, read now: a bad file (or one that does not fit the scenario) is an error
  // here, not a message box later.
  ag::EngineCalibration calibration;
  if (parser.isSet(camera) || parser.isSet(right_camera) || parser.isSet(kinematics)) {
    if (parser.isSet(head))
      return fail(QCoreApplication::translate(
          "main",
          "--camera, --right-camera and --kinematics are for scenarios and recordings; a head "
          "takes its files from its head file"));
    try {
      calibration = ag::EngineCalibration::Load(parser.value(camera).toStdString(),
                                                parser.value(kinematics).toStdString(),
                                                parser.value(right_camera).toStdString());
      const QString scenario_path = parser.isSet(scenario) ? scenario_file
                                    : parser.isSet(recording)
                                        ? QString()
                                        : ResourceDir() + "/scenarios/look_at_cup.json";
      if (!scenario_path.isEmpty()) {  // a recording's own camera is only known once it loads
        const ag::sim::Scenario s = ag::sim::LoadScenario(scenario_path.toStdString());
        calibration.CamerasFor(ag::sim::ScenarioCameras(s));
        calibration.KinematicsFor(ag::sim::ScenarioKinematics(s));
      }
    } catch (const std::exception& e) {
      return fail(QString::fromStdString(e.what()));
    }
  }

  QSettings settings;
  // The ROS 2 bridge: on with --ros2 or when the menu's switch was left on; the domain from
  // --ros2-domain, else ROS_DOMAIN_ID, else 0; loopback and images from the command line only.
  ag::ros2::Ros2Options ros2_options;
  ros2_options.enabled = parser.isSet(ros2) || settings.value("ros2/enabled", false).toBool();
  ros2_options.loopback = parser.isSet(ros2_loopback);
  if (parser.isSet(ros2_domain)) {
    const auto id = ag::ros2::ParseDomainId(parser.value(ros2_domain).toStdString());
    if (!id)
      return fail(QCoreApplication::translate(
          "main", "--ros2-domain must be a whole number from 0 to 232"));
    ros2_options.domain_id = *id;
  } else {
    try {
      ros2_options.domain_id = ag::ros2::DefaultDomainId();
    } catch (const std::exception& e) {
      if (ros2_options.enabled) return fail(QString::fromStdString(e.what()));
    }
  }
  if (parser.isSet(ros2_images)) {
    const std::optional<double> hz = number(ros2_images);
    if (!hz || !(*hz >= 0 && *hz <= 1000))
      return fail(QCoreApplication::translate("main", "--ros2-images needs 0 to 1000 Hz"));
    ros2_options.image_rate_hz = *hz;
  }
  if (std::string error; !ros2_options.Check(&error)) ros2_options = ag::ros2::Ros2Options();
  ag::LanguageManager languages;
  const QString lang =
      parser.isSet(language) ? parser.value(language) : settings.value("language", "en").toString();
  if (!languages.SetLanguage(lang)) {
    if (parser.isSet(language))
      return fail(
          QCoreApplication::translate("main", "unknown language '%1' (en, de, ja, sv)").arg(lang));
    languages.SetLanguage("en");
  }

  ag::MainWindow window(ResourceDir(), &languages, &settings);
  window.Controller()->SetSpeed(speed_x);
  window.Stereo()->SetLayer(
      static_cast<ag::StereoView::Layer>(layers.indexOf(parser.value(layer))));
  window.Plots()->setCurrentIndex(plots.indexOf(parser.value(plot)));
  window.SetVisionGaze(parser.value(gaze_source) == "vision");
  window.SetEngineCalibration(calibration);
  window.SetRos2(ros2_options, false);  // before a session opens: nothing to reopen yet
  window.show();
  if (parser.isSet(head)) {
    window.OpenHead(QFileInfo(parser.value(head)).absoluteFilePath(), true);
  } else if (parser.isSet(recording)) {
    window.OpenRecording(parser.value(recording), true);
  } else if (parser.isSet(scenario)) {
    window.OpenScenario(QFileInfo(scenario_file).absoluteFilePath(), true);
  } else {
    window.OpenScenario(ResourceDir() + "/scenarios/look_at_cup.json", false);
  }

  int exit_code = 0;
  if (quit_s >= 0) {
    const QString shot = parser.value(screenshot);
    QTimer::singleShot(static_cast<int>(quit_s * 1000), &window, [&, shot] {
      if (!shot.isEmpty()) {
        window.RefreshAll();
        QApplication::processEvents();
        if (!window.grab().save(shot)) {
          std::fprintf(stderr, "activegaze: cannot write %s\n", shot.toLocal8Bit().constData());
          exit_code = 1;
        } else {
          std::fprintf(stderr, "activegaze: screenshot %s\n", shot.toLocal8Bit().constData());
        }
      }
      window.close();
      QApplication::quit();
    });
  } else if (parser.isSet(screenshot)) {
    return fail(QCoreApplication::translate("main", "--screenshot needs --quit-after"));
  }
  const int rc = app.exec();
  return exit_code ? exit_code : rc;
}
