#include "core/pipeline/visca_zoom_head.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/serial/serial_port.h"
#include "core/util/strict_number.h"

namespace ag {

ZoomSpec ParseZoomSpec(const std::string& text) {
  ZoomSpec spec;
  if (text == "simulated") return spec;
  const std::string prefix = "visca:";
  if (text.rfind(prefix, 0) != 0)
    throw std::invalid_argument("--zoom must be simulated or visca:PORT[,baud=N], got '" +
                                QuoteForError(text) + "'");
  spec.driver = "visca";
  std::string rest = text.substr(prefix.size());
  const auto comma = rest.find(',');
  spec.port = rest.substr(0, comma);
  if (spec.port.empty()) throw std::invalid_argument("--zoom visca: needs a port");
  if (comma != std::string::npos) {
    const std::string item = rest.substr(comma + 1);
    const auto n = item.rfind("baud=", 0) == 0 ? ParseStrictInt(item.substr(5)) : std::nullopt;
    if (!n || *n <= 0 || *n > 4000000 || SerialSpeedConstant(static_cast<int>(*n)) == 0)
      throw std::invalid_argument("--zoom: bad item '" + QuoteForError(item) +
                                  "' (baud=a standard rate)");
    spec.baud = static_cast<int>(*n);
  }
  return spec;
}

ViscaZoomHead::ViscaZoomHead(const ZoomSpec& spec, Clock* clock, double zoom_min, double zoom_max,
                             double initial_zoom) {
  const visca::ZoomTable table =
      spec.table.empty() ? visca::ZoomTable::FcbIx11a() : visca::ZoomTable(spec.table);
  std::string path = spec.port;
  if (spec.Emulated()) {
    pty_ = std::make_unique<PtyDevice>();
    ViscaEmulatorOptions o;
    o.initial_position = table.PositionFor(std::max(1.0, initial_zoom)).position;
    o.max_position = table.MaxPosition();  // the lens the head file describes
    emulator_ = std::make_unique<ViscaEmulator>(*pty_, clock, o);
    emulator_->Start();
    path = pty_->SlavePath();
  }
  ViscaZoomOptions options;
  options.zoom_min = std::max(table.MinMagnification(), zoom_min);
  options.zoom_max = std::min(table.MaxMagnification(), zoom_max);
  driver_ = std::make_unique<ViscaZoomDriver>(
      std::make_unique<SerialPort>(path, SerialOptions{spec.baud}), clock, options, table);
}

ViscaZoomHead::~ViscaZoomHead() {
  driver_.reset();
  if (emulator_) emulator_->Stop();
}

}  // namespace ag
