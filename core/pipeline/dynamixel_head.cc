#include "core/pipeline/dynamixel_head.h"

#include <sstream>
#include <stdexcept>

#include "core/util/strict_number.h"

namespace ag {

// The driver's port to the in-process emulator: each write returns once the emulator has handled
// its bytes. On a stepped session's virtual clock a goal written at t then acts from t, as on a
// real bus (the servo acts within microseconds), and never from whenever the emulator's thread
// happens to run: the run is the same every time.
class EmulatorPacedLink : public ByteLink {
 public:
  EmulatorPacedLink(ByteLink* link, const dxl::ServoEmulator* emulator)
      : link_(link), emulator_(emulator) {}
  void Write(const std::uint8_t* data, std::size_t n) override {
    link_->Write(data, n);
    written_ += n;
    // A time-out (a stalled emulator thread on a loaded machine) keeps the count: the bytes are
    // still on their way, and the next write waits for them too. Only an emulator that stopped
    // serving loses bytes for good.
    if (!emulator_->WaitHandled(written_, 0.5) && !emulator_->Serving())
      written_ = emulator_->BytesHandled();
  }
  std::size_t Read(std::uint8_t* out, std::size_t max, double timeout_s) override {
    return link_->Read(out, max, timeout_s);
  }
  void DiscardInput() override { link_->DiscardInput(); }
  std::string Name() const override { return link_->Name(); }
  // Opening the port again flushes what the emulator had not read yet: count from here.
  void Reopen() override {
    link_->Reopen();
    written_ = emulator_->BytesHandled();
  }

 private:
  ByteLink* link_;
  const dxl::ServoEmulator* emulator_;
  std::uint64_t written_ = 0;
};

MotorSpec ParseMotorSpec(const std::string& text) {
  MotorSpec spec;
  if (text == "simulated") return spec;
  const std::string prefix = "dynamixel:";
  if (text.rfind(prefix, 0) != 0)
    throw std::invalid_argument(
        "--motors must be simulated or dynamixel:PORT[,ids=..][,baud=N], got '" +
        QuoteForError(text) + "'");
  spec.driver = "dynamixel";
  std::stringstream in(text.substr(prefix.size()));
  std::string token, key;
  bool first = true, ids_given = false, baud_given = false;
  if (!text.empty() && text.back() == ',') throw std::invalid_argument("--motors: a trailing ','");
  while (std::getline(in, token, ',')) {
    if (first) {
      if (token.empty()) throw std::invalid_argument("--motors dynamixel: needs a port");
      spec.port = token;
      first = false;
      continue;
    }
    std::string value = token;
    if (const auto eq = token.find('='); eq != std::string::npos) {
      key = token.substr(0, eq);
      value = token.substr(eq + 1);
      if (key == "ids") {
        if (ids_given) throw std::invalid_argument("--motors: ids= given twice");
        spec.ids.clear();
        ids_given = true;
      } else if (key == "baud" && baud_given) {
        throw std::invalid_argument("--motors: baud= given twice");
      }
      baud_given |= key == "baud";
    }
    const auto n = ParseStrictInt(value);
    if (key == "ids" && n && *n >= 0 && *n <= 252) {
      spec.ids.push_back(static_cast<std::uint8_t>(*n));
    } else if (key == "baud" && n && *n > 0 && *n <= 4000000 &&
               SerialSpeedConstant(static_cast<int>(*n)) != 0) {
      spec.baud = static_cast<int>(*n);
    } else {
      throw std::invalid_argument(
          "--motors: bad item '" + QuoteForError(token) +
          "' (ids=PAN,TILT,LEFT,RIGHT with IDs 0-252, baud=a standard rate)");
    }
  }
  if (spec.port.empty()) throw std::invalid_argument("--motors dynamixel: needs a port");
  if (ids_given && spec.ids.size() != kNumJoints)
    throw std::invalid_argument("--motors: ids= needs four IDs (pan, tilt, left, right vergence)");
  for (int i = 0; i < kNumJoints; ++i)
    for (int j = 0; j < i; ++j)
      if (spec.ids[i] == spec.ids[j])
        throw std::invalid_argument("--motors: servo ID " + std::to_string(spec.ids[i]) +
                                    " given for two joints");
  return spec;
}

DynamixelHead::DynamixelHead(const MotorSpec& spec, const HeadKinematics& kinematics, Clock* clock,
                             const JointState& initial, const DynamixelHeadOptions& options) {
  DynamixelHeadOptions o = options;
  for (int i = 0; i < kNumJoints; ++i) o.joints[i].id = spec.ids.at(i);
  std::string path = spec.port;
  if (spec.Emulated()) {
    pty_ = std::make_unique<PtyDevice>();
    emulator_ = std::make_unique<dxl::ServoEmulator>(spec.ids, clock);
    for (int i = 0; i < kNumJoints; ++i) {
      const Joint j = static_cast<Joint>(i);
      emulator_->Place(spec.ids[i], o.joints[i].direction * (initial[j] - o.joints[i].offset_rad));
    }
    emulator_->Start(pty_.get());
    path = pty_->SlavePath();
    // A stepped session's virtual clock stands still while the bus talks: replies are never late
    // in its time, so the timeout is only a guard against a wedged emulator thread.
    o.bus.reply_timeout_s = std::max(o.bus.reply_timeout_s, 0.5);
  }
  port_ = std::make_unique<SerialPort>(path, SerialOptions{spec.baud});
  port_name_ = path;
  ByteLink* link = port_.get();
  if (emulator_) {
    paced_ = std::make_unique<EmulatorPacedLink>(port_.get(), emulator_.get());
    link = paced_.get();
  }
  driver_ = std::make_unique<DynamixelMotorDriver>(link, kinematics, clock, o);
}

DynamixelHead::~DynamixelHead() {
  driver_.reset();
  paced_.reset();
  port_.reset();
  if (emulator_) emulator_->Stop();
}

}  // namespace ag
