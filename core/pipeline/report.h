// The run report of `activegaze-cli run`: what the engine did, scored against the simulator's
// ground truth. Keys and units: docs/report.md (a contract other tools read).
#pragma once

#include "core/control/motor_driver.h"

#include <string>
#include <vector>

#include "core/pipeline/attention_report.h"
#include "core/pipeline/behaviour.h"
#include "core/pipeline/face_report.h"
#include "core/sim/world.h"

namespace ag {

struct SearchEvaluation {
  SearchRecord record;
  bool found = false;            // the found point is on the looked-at object
  std::string found_object_id;   // the object within 5 cm of the found point ("" if none)
  std::string true_object_id;    // what the person looked at when the gaze became steady
  double object_error_m = -1.0;  // found point to the true gaze line's chord through the true
                                 // object (entry to exit surface point); -1 when not completed
  double object_entry_error_m = -1.0;  // found point to the entry surface point (the person's side)
  double t_search_s = -1.0;            // steady gaze to object found
};

struct RunReport {
  std::string scenario, search, gaze_source, mode;
  std::string motors = "simulated";  // "simulated" or "dynamixel:PORT"
  std::string motor_status = "ok";   // the motor driver's status at the end, with its last error
  std::string zoom = "simulated";    // "simulated" or "visca:PORT"
  std::string zoom_status = "ok";
  std::string cameras = "simulator";  // the cameras (a live session's devices or videos)
  // "ok", "ended: ..." (a video's end), "disconnected: ..." (a camera unplugged or failed)
  std::string camera_status = "ok";
  // The camera model and head kinematics the engine ran on: the file's path, or "scenario" (the
  // simulator's truth), "default" (a live session or a recording without one), "given" (set in
  // code).
  std::string engine_camera = "scenario";
  std::string engine_right_camera = "scenario";  // the right camera's (engine_camera's when alike)
  std::string engine_kinematics = "scenario";
  std::uint64_t frames = 0;
  double wall_s = 0.0, sim_s = 0.0;
  std::vector<EngineEvent> events;
  std::vector<SearchEvaluation> searches;
  // False when there is no ground truth (a replay without its scenario): then success_rate and
  // every truth-based field is written as null, never as 0.
  bool scored = true;
  double success_rate = 0.0;     // fraction of searches that found the looked-at object
  double object_error_m = -1.0;  // worst over the searches
  double t_search_s = -1.0;      // worst over the searches
  int watchdog_holds = 0;
  long safety_clamps = 0;
  AttentionReport attention;  // written when evaluated (a simulated run with attention on)
  FaceReport face;            // written when evaluated (a simulated run with vision gaze)
};

SearchEvaluation EvaluateSearch(const sim::World& world, const SearchRecord& record);
// Fills searches and the summary fields from the records.
void Summarise(const sim::World& world, const std::vector<SearchRecord>& records,
               RunReport* report);
std::string ReportToJson(const RunReport& report);

// The search of the report whose steady gaze fell within [t_start_s, t_end_s) while the person
// looked at object_id; nullptr when there is none (the look was never searched).
const SearchEvaluation* SearchOfLook(const RunReport& report, const std::string& object_id,
                                     double t_start_s, double t_end_s);
// A search counts as having found the looked-at object when its found point is on it and within
// max_error_m of the true gaze line's chord through it (search_sweep and evaluation_sweep: 3 cm).
bool FoundWithin(const SearchEvaluation& search, double max_error_m);

// A device's status for the report keys motor_status and zoom_status: "ok", or "fault: ..." /
// "disconnected: ..." with the driver's message.
std::string DriverStatusText(DriverStatus status, const std::string& message);

}  // namespace ag
