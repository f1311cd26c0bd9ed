// The head's zoom lens on a VISCA camera, for a session: `--zoom visca:PORT` or `visca:emulated`
// (the FCB camera emulator on a pseudo-terminal in this process, at the session's clock, the lens
// placed at the scenario's initial zoom). The driver talks from its own I/O thread on wall-clock
// timeouts, so a VISCA zoom needs a real-time session. Owns everything it opens.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/serial/pty_device.h"
#include "core/visca/visca_emulator.h"
#include "core/visca/visca_zoom_driver.h"

namespace ag {

struct ZoomSpec {
  std::string driver = "simulated";  // "simulated" or "visca"
  std::string port;                  // visca: a device path or "emulated"
  int baud = 9600;
  // The lens's zoom position at each magnification (a head file's zoom.magnifications and
  // zoom.positions); empty: the FCB-IX11A table of visca_zoom_table.h.
  std::vector<visca::ZoomTablePoint> table;
  bool Emulated() const { return driver == "visca" && port == "emulated"; }
};

// "simulated", "visca:PORT", "visca:PORT,baud=N". Throws std::invalid_argument.
ZoomSpec ParseZoomSpec(const std::string& text);

class ViscaZoomHead {
 public:
  // Throws LinkError (naming the port) when the camera does not answer.
  ViscaZoomHead(const ZoomSpec& spec, Clock* clock, double zoom_min, double zoom_max,
                double initial_zoom);
  ~ViscaZoomHead();

  ViscaZoomDriver& Driver() { return *driver_; }
  ViscaEmulator* Emulator() { return emulator_.get(); }

 private:
  std::unique_ptr<PtyDevice> pty_;
  std::unique_ptr<ViscaEmulator> emulator_;
  std::unique_ptr<ViscaZoomDriver> driver_;
};

}  // namespace ag
