#include "core/dynamixel/dynamixel_bus.h"

#include <algorithm>
#include <chrono>

#include "core/util/check.h"

namespace ag::dxl {
namespace {

std::string Servo(std::uint8_t id) { return "servo " + std::to_string(id); }

}  // namespace

bool BusOptions::Check() const {
  return reply_timeout_s > 0 && reply_timeout_s <= 5 && retries >= 0 && retries <= 10;
}

DynamixelBus::DynamixelBus(ByteLink* link, const BusOptions& options)
    : link_(link), options_(options), link_name_(link->Name()) {
  THROW_CHECK_MSG(options.Check(), "Dynamixel bus options out of range");
}

void DynamixelBus::Send(const Packet& p) {
  // A late reply to an earlier instruction must not be taken for this one's.
  link_->DiscardInput();
  decoder_.Clear();
  link_->Write(Encode(p));
}

std::optional<Packet> DynamixelBus::Receive(std::uint8_t id, bool* corrupt, int data_bytes) {
  auto got = ReceiveAll({id}, options_.reply_timeout_s, data_bytes, corrupt);
  if (got.empty()) return std::nullopt;
  return got.begin()->second;
}

std::map<std::uint8_t, Packet> DynamixelBus::ReceiveAll(const std::vector<std::uint8_t>& ids,
                                                        double timeout_s, int data_bytes,
                                                        bool* corrupt) {
  const int crc_before = decoder_.CrcErrors(), framing_before = decoder_.FramingErrors();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::map<std::uint8_t, Packet> got;
  std::uint8_t buf[256];
  for (;;) {
    while (auto p = decoder_.Next()) {
      // Our own echo (half-duplex adapters) or an unexpected servo's packet is not a reply.
      if (!p->IsStatus() || got.count(p->id)) continue;
      if (data_bytes >= 0 && (p->Error() & 0x7F) == 0 &&
          static_cast<int>(p->Data().size()) != data_bytes) {
        ++counters_.stale;  // a late answer to an earlier instruction
        continue;
      }
      if (std::find(ids.begin(), ids.end(), p->id) != ids.end()) got.emplace(p->id, *p);
    }
    *corrupt = decoder_.CrcErrors() != crc_before || decoder_.FramingErrors() != framing_before;
    if (got.size() == ids.size()) return got;
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return got;
    const std::size_t n = link_->Read(buf, sizeof buf, left);
    decoder_.Feed(buf, n);
  }
}

void DynamixelBus::ReopenLink() {
  link_->Reopen();
  link_->DiscardInput();
}

void DynamixelBus::SetReplyTimeout(double seconds) {
  BusOptions o = options_;
  o.reply_timeout_s = seconds;
  THROW_CHECK_MSG(o.Check(), "reply timeout " << seconds << " s outside 0 to 5 s");
  options_ = o;
}

BusResult DynamixelBus::Transact(const Packet& instruction, Packet* reply, int data_bytes) {
  BusResult r;
  r.id = instruction.id;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    if (attempt > 0) ++counters_.retries;
    ++counters_.transactions;
    Send(instruction);
    bool corrupt = false;
    auto p = Receive(instruction.id, &corrupt, data_bytes);
    if (!p) {
      corrupt ? ++counters_.corrupt : ++counters_.timeouts;
      r.status = corrupt ? BusStatus::kCorrupt : BusStatus::kTimeout;
      r.message = corrupt ? Servo(r.id) + " on " + link_name_ + ": corrupt reply (CRC or framing)"
                          : Servo(r.id) + " on " + link_name_ + ": no answer within " +
                                std::to_string(static_cast<int>(options_.reply_timeout_s * 1000)) +
                                " ms";
      continue;
    }
    r.error = p->Error();
    if ((r.error & 0x7F) != 0) {
      ++counters_.servo_errors;
      r.status = BusStatus::kServoError;
      r.message = Servo(r.id) + " on " + link_name_ + ": " + StatusErrorText(r.error);
      *reply = *p;
      return r;  // the servo understood and refused: retrying will not help
    }
    r.status = BusStatus::kOk;
    r.message.clear();
    *reply = *p;
    return r;
  }
  r.message += " after " + std::to_string(options_.retries + 1) + " attempts";
  return r;
}

BusResult DynamixelBus::Ping(std::uint8_t id, std::uint16_t* model, std::uint8_t* firmware) {
  Packet reply;
  BusResult r = Transact(PingPacket(id), &reply, 3);
  if (!r.ok()) return r;
  const auto d = reply.Data();
  if (d.size() != 3) {
    r.status = BusStatus::kCorrupt;
    r.message = Servo(id) + " on " + link_name_ + ": ping reply of " + std::to_string(d.size()) +
                " data bytes (3 expected)";
    return r;
  }
  if (model) *model = static_cast<std::uint16_t>(d[0] | (d[1] << 8));
  if (firmware) *firmware = d[2];
  return r;
}

BusResult DynamixelBus::Read(std::uint8_t id, std::uint16_t address, std::uint16_t length,
                             std::vector<std::uint8_t>* data) {
  Packet reply;
  BusResult r = Transact(ReadPacket(id, address, length), &reply, length);
  if (!r.ok()) return r;
  *data = reply.Data();
  if (data->size() != length) {
    r.status = BusStatus::kCorrupt;
    r.message = Servo(id) + " on " + link_name_ + ": read of " + std::to_string(length) +
                " bytes answered with " + std::to_string(data->size());
  }
  return r;
}

BusResult DynamixelBus::Write(std::uint8_t id, std::uint16_t address,
                              const std::vector<std::uint8_t>& data) {
  Packet reply;
  return Transact(WritePacket(id, address, data), &reply, 0);
}

BusResult DynamixelBus::SyncRead(std::uint16_t address, std::uint16_t length,
                                 const std::vector<std::uint8_t>& ids,
                                 std::map<std::uint8_t, std::vector<std::uint8_t>>* data) {
  data->clear();
  BusResult refused;  // a servo that answered with an error (not retried: it understood)
  BusResult missing_result;
  std::uint8_t alert_id = 0, alert = 0;
  std::vector<std::uint8_t> pending = ids;
  for (int attempt = 0; attempt <= options_.retries && !pending.empty(); ++attempt) {
    if (attempt > 0) ++counters_.retries;
    ++counters_.transactions;
    Send(SyncReadPacket(address, length, pending));
    bool corrupt = false;
    // The servos answer in turn, one reply time each.
    const auto got =
        ReceiveAll(pending, options_.reply_timeout_s * pending.size(), length, &corrupt);
    std::vector<std::uint8_t> missing;
    for (std::uint8_t id : pending) {
      const auto it = got.find(id);
      if (it != got.end() && (it->second.Error() & 0x7F) != 0) {  // the error byte first
        ++counters_.servo_errors;
        if (refused.ok())
          refused = {BusStatus::kServoError, id, it->second.Error(),
                     Servo(id) + " on " + link_name_ + ": " + StatusErrorText(it->second.Error())};
        continue;
      }
      if (it == got.end() || it->second.Data().size() != length) {
        const bool bad = corrupt || it != got.end();
        bad ? ++counters_.corrupt : ++counters_.timeouts;
        missing_result = {bad ? BusStatus::kCorrupt : BusStatus::kTimeout, id, 0,
                          Servo(id) + " on " + link_name_ +
                              (bad ? ": corrupt sync read reply" : ": no answer to a sync read")};
        missing.push_back(id);
        continue;
      }
      if (it->second.Error() & kAlertBit) alert = kAlertBit, alert_id = id;
      (*data)[id] = it->second.Data();
    }
    pending = missing;
  }
  if (!refused.ok()) return refused;
  if (!pending.empty()) {
    missing_result.message += " after " + std::to_string(options_.retries + 1) + " attempts";
    return missing_result;
  }
  BusResult ok;
  ok.error = alert;
  ok.id = alert_id;
  return ok;
}

void DynamixelBus::SyncWrite(std::uint16_t address, const std::vector<std::uint8_t>& ids,
                             const std::vector<std::vector<std::uint8_t>>& data) {
  ++counters_.transactions;
  link_->Write(Encode(SyncWritePacket(address, ids, data)));
}

}  // namespace ag::dxl
