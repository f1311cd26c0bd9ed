// A byte stream to a device: a serial port, or the device side of a pseudo-terminal (emulators).
// Every serial protocol (Dynamixel, VISCA) talks through this interface. Implementations are not
// thread-safe: one owner reads and writes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ag {

// The link failed for good (the port is gone, a write could not complete): the message names the
// device and the cause. A read that times out is not an error (Read returns 0).
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteLink {
 public:
  virtual ~ByteLink() = default;
  // Writes every byte (waiting up to the link's write timeout), or throws LinkError.
  virtual void Write(const std::uint8_t* data, std::size_t n) = 0;
  void Write(const std::vector<std::uint8_t>& bytes) { Write(bytes.data(), bytes.size()); }
  // Reads what has arrived, up to max bytes, waiting at most timeout_s for the first byte; 0 on a
  // timeout. Throws LinkError when the device is gone.
  virtual std::size_t Read(std::uint8_t* out, std::size_t max, double timeout_s) = 0;
  // Drops whatever has arrived and not been read (a stale reply after a timeout).
  virtual void DiscardInput() = 0;
  // The device's name for messages ("/dev/ttyUSB0").
  virtual std::string Name() const = 0;
  // Closes and opens the device again by its name, for a device that went away and came back (a
  // USB adapter unplugged and plugged in again); throws LinkError when it cannot be opened. Links
  // that cannot go away do nothing.
  virtual void Reopen() {}
};

}  // namespace ag
