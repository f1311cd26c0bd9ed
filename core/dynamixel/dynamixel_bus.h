// Transactions on a Dynamixel Protocol 2.0 bus over a ByteLink: ping, read, write, sync read and
// sync write, each with a reply timeout and retries. Expected failures (no answer, a corrupt
// reply, an error in the status packet) come back as a BusResult naming the servo and the cause;
// a link that is gone throws LinkError. Not thread-safe: one owner (the motor driver) serialises
// the transactions.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/dynamixel/protocol.h"
#include "core/serial/byte_link.h"

namespace ag::dxl {

struct BusOptions {
  // Time for a reply to arrive after the instruction has been sent: the servo's return delay
  // (250 us by default on X-series) plus the transfer; generous for USB adapters' latency.
  double reply_timeout_s = 0.02;
  int retries = 2;  // further attempts after a timeout or a corrupt reply (not for sync write)
  bool Check() const;
};

enum class BusStatus { kOk, kTimeout, kCorrupt, kServoError };

struct BusResult {
  BusStatus status = BusStatus::kOk;
  std::uint8_t id = 0;     // the servo concerned
  std::uint8_t error = 0;  // the status packet's error byte (kServoError, or an alert with kOk)
  std::string message;     // empty when kOk
  bool ok() const { return status == BusStatus::kOk; }
};

struct BusCounters {
  long transactions = 0, timeouts = 0, corrupt = 0, retries = 0, servo_errors = 0;
  long stale = 0;  // late replies to earlier instructions, skipped
};

class DynamixelBus {
 public:
  DynamixelBus(ByteLink* link, const BusOptions& options = {});

  // Model number (address 0) and firmware version from the ping's status.
  BusResult Ping(std::uint8_t id, std::uint16_t* model = nullptr, std::uint8_t* firmware = nullptr);
  BusResult Read(std::uint8_t id, std::uint16_t address, std::uint16_t length,
                 std::vector<std::uint8_t>* data);
  BusResult Write(std::uint8_t id, std::uint16_t address, const std::vector<std::uint8_t>& data);
  BusResult WriteValue(std::uint8_t id, std::uint16_t address, std::int64_t value, int bytes) {
    return Write(id, address, LittleEndian(value, bytes));
  }
  // One instruction, one status packet per servo in order; data[id] for every servo that
  // answered. Retries the servos that did not.
  BusResult SyncRead(std::uint16_t address, std::uint16_t length,
                     const std::vector<std::uint8_t>& ids,
                     std::map<std::uint8_t, std::vector<std::uint8_t>>* data);
  // No reply (broadcast).
  void SyncWrite(std::uint16_t address, const std::vector<std::uint8_t>& ids,
                 const std::vector<std::vector<std::uint8_t>>& data);

  // The wait for each reply (BusOptions::reply_timeout_s), e.g. longer while connecting.
  void SetReplyTimeout(double seconds);
  double ReplyTimeout() const { return options_.reply_timeout_s; }

  const BusCounters& Counters() const { return counters_; }
  const std::string& LinkName() const { return link_name_; }
  // The link opened again (ByteLink::Reopen; throws LinkError), its stale input dropped.
  void ReopenLink();

 private:
  void Send(const Packet& p);
  // Waits for a status packet from `id`; nullopt on timeout (*corrupt set when bad bytes came).
  // `data_bytes`: the reply's data length for this instruction; a status packet from the servo
  // without an error and with another length is a late reply to an earlier instruction (its retry
  // answered twice) and is skipped. Negative: any length.
  std::optional<Packet> Receive(std::uint8_t id, bool* corrupt, int data_bytes = -1);
  // Collects status packets from any of `ids` (the first from each) until all have come or the
  // time is up; *corrupt set when bad bytes came.
  std::map<std::uint8_t, Packet> ReceiveAll(const std::vector<std::uint8_t>& ids, double timeout_s,
                                            int data_bytes,
                                            bool* corrupt);
  BusResult Transact(const Packet& instruction, Packet* reply, int data_bytes);

  ByteLink* link_;
  BusOptions options_;
  std::string link_name_;
  Decoder decoder_;
  BusCounters counters_;
};

}  // namespace ag::dxl
