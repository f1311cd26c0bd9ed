// ViscaZoomDriver: the ZoomDriver of a Sony FCB block camera (FCB-IX11A) over VISCA/RS-232.
//
// It owns its ByteLink (usually a SerialPort at 9600 baud) and talks to the camera only from its
// own I/O thread, so CommandZoom() and Read() never wait for the serial line: CommandZoom stores
// the wanted magnification, the thread converts it to a zoom position (visca::ZoomTable) and sends
// CAM_Zoom Direct. The same target is not sent again while it executes or once it has completed;
// a different target first cancels the executing command (Command Cancel, 8x 2p FF) so the lens
// turns at once instead of finishing the old move. The thread inquires the zoom position
// (CAM_ZoomPosInq) at most once per inquiry period of the driver's clock; Read() returns the last
// measurement (an inquiry answer, or the target when its Completion arrives) with the clock time
// it was taken; it does not extrapolate.
//
// Failures: each exchange waits `reply_timeout_s` (wall clock) for its answer and is retried
// `retries` times on a timeout, a corrupt answer (counted separately) or an error reply.
//   - Connecting (the constructor: AddressSet, IF_Clear, one inquiry) throws LinkError naming the
//     port when the camera does not answer.
//   - A camera that stops answering (retries exhausted) makes Status() kDisconnected; the driver
//     keeps inquiring once per inquiry period and returns to kOk when the camera answers again.
//   - The port disappearing (LinkError) makes Status() kDisconnected for good; the thread ends.
//   - Error replies that persist through the retries (e.g. "command not executable") make
//     Status() kFault until a later command or inquiry succeeds.
// LastError() says why, naming the port.
//
// Thread-safety: all public methods are thread-safe (the control thread commands while the capture
// thread reads).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/control/motor_driver.h"
#include "core/serial/byte_link.h"
#include "core/util/clock.h"
#include "core/util/worker.h"
#include "core/visca/visca_protocol.h"
#include "core/visca/visca_zoom_table.h"

namespace ag {

struct ViscaZoomOptions {
  int camera_address = 1;          // VISCA address of the camera, 1-7
  double reply_timeout_s = 0.2;    // wall-clock wait for each answer (9600 baud: a packet ~10 ms)
  int retries = 2;                 // further tries after a failed exchange, 0-10
  double inquiry_period_s = 0.05;  // at most one zoom position inquiry per period (driver clock)
  double zoom_min = 1.0;           // magnification range commands are clamped to; within the
  double zoom_max = 10.0;          //   lens table (FCB-IX11A: 1-10, optical)
  double idle_poll_s = 0.005;      // wall-clock wake-up period of the I/O thread
  bool Check() const;
};

// Counters of the driver's traffic, for reports and tests.
struct ViscaZoomCounters {
  std::uint64_t zoom_commands_sent = 0;  // CAM_Zoom Direct packets written (retries included)
  std::uint64_t cancels_sent = 0;
  std::uint64_t inquiries_sent = 0;
  std::uint64_t replies = 0;          // well-formed replies from the camera
  std::uint64_t timeouts = 0;         // exchanges that got no answer in time
  std::uint64_t corrupt_replies = 0;  // framing errors and malformed or unexpected answers
  std::uint64_t error_replies = 0;    // z0 6y ee FF answers other than canceled / no socket
  std::uint64_t retries = 0;          // exchanges sent again
  std::uint64_t completions = 0;      // Completions of zoom commands
  std::uint64_t loops = 0;            // passes of the I/O thread
};

class ViscaZoomDriver : public ZoomDriver, private Worker {
 public:
  // Takes the link (e.g. std::make_unique<SerialPort>("/dev/ttyUSB1", SerialOptions{9600})),
  // connects and starts the I/O thread. Throws CheckError on bad options or a null link/clock,
  // LinkError when the camera does not answer ("VISCA camera on /dev/ttyUSB1 did not answer the
  // address set within 0.2 s (3 tries): check the cable, power and baud rate (9600)").
  ViscaZoomDriver(std::unique_ptr<ByteLink> link, Clock* clock,
                  const ViscaZoomOptions& options = {},
                  const visca::ZoomTable& table = visca::ZoomTable::FcbIx11a());
  ~ViscaZoomDriver() override;  // stops the I/O thread; the lens keeps its last command

  void CommandZoom(double zoom) override;  // CheckError when not finite; clamped to the range
  ZoomReading Read() override;
  DriverStatus Status() const override;

  std::string LastError() const;  // why the status last left kOk ("" if it never did)
  // ZoomDriver's reason: LastError() while the status is not kOk, else empty.
  std::string StatusMessage() const override;
  ViscaZoomCounters Counters() const;
  const std::string& PortName() const { return port_name_; }

  // Event waits for tests and start-up code; timeout_s is a wall-clock guard. Each returns
  // whether the condition holds.
  bool WaitForStatus(DriverStatus status, double timeout_s) const;
  bool WaitForMeasurement(double t_s, double timeout_s) const;  // a reading taken at >= t_s
  bool WaitForCounters(const std::function<bool(const ViscaZoomCounters&)>& pred,
                       double timeout_s) const;

 private:
  enum class Outcome { kAnswer, kTimeout, kCorrupt };
  // What a reply is to the exchange waiting for it: its answer, something else (dispatched), or
  // an answer that cannot be right (counted corrupt, the exchange is retried).
  enum class Match { kOther, kAnswer, kCorrupt };
  using Matcher = std::function<Match(const visca::Reply&)>;

  void Connect();
  void Run() override;
  void ServiceOnce();
  void MaybeSendZoom();
  bool InquireNow();  // one zoom position inquiry; false when it failed
  bool Cancel(int socket);
  // Writes the request and waits for its answer; other replies go to Dispatch. Retries; nullopt
  // when every try failed (the status is then kDisconnected, with the message).
  std::optional<visca::Reply> Request(const visca::Bytes& request, const Matcher& is_answer,
                                      const std::string& what,
                                      std::uint64_t ViscaZoomCounters::*sent_counter);
  Outcome Exchange(const visca::Bytes& request, const Matcher& is_answer, visca::Reply* answer);
  // Reads what has arrived (waiting up to timeout_s for the first byte) and handles the frames in
  // order up to the answer, if one came (the rest stay pending); sets *corrupt on broken input.
  std::optional<visca::Reply> Pump(double timeout_s, const Matcher& is_answer, bool* corrupt);
  void Dispatch(const visca::Reply& reply);
  bool FromCamera(const visca::Reply& reply) const;
  void Measured(std::uint16_t position);
  void SetStatus(DriverStatus status, const std::string& error);
  void Count(std::uint64_t ViscaZoomCounters::*counter, std::uint64_t n = 1);
  bool Stopping() const;
  std::string NoAnswerMessage(const std::string& what) const;

  const std::unique_ptr<ByteLink> link_;
  Clock* const clock_;
  const ViscaZoomOptions options_;
  const visca::ZoomTable table_;
  const std::string port_name_;
  const int baud_;  // 0 when the link is not a SerialPort

  // Owned by the I/O thread (and the constructor before it starts).
  visca::PacketFramer framer_;
  std::map<int, std::uint16_t> executing_;  // socket -> target of an acknowledged Direct
  std::optional<std::uint16_t> completed_target_;
  std::optional<std::uint16_t> failed_target_;
  std::optional<std::uint16_t> last_sent_target_;
  std::deque<visca::Frame> pending_;  // framed, not yet handled
  double last_inquiry_t_s_ = 0;
  bool port_gone_ = false;
  bool fault_from_zoom_ = false, fault_from_inquiry_ = false;

  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::optional<std::uint16_t> desired_;  // the wanted zoom position
  bool fresh_command_ = false;            // CommandZoom called since the thread last looked
  bool wake_ = false;
  bool stopping_ = false;
  ZoomReading reading_;
  bool have_reading_ = false;
  DriverStatus status_ = DriverStatus::kOk;
  std::string last_error_;
  ViscaZoomCounters counters_;
};

}  // namespace ag
