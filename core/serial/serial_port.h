// A serial port through POSIX termios: raw 8N1, a standard baud rate, exclusive access, reads with
// a timeout (poll). Opening names the port in every error: missing, not a terminal, busy, baud rate
// not supported. Not thread-safe.
#pragma once

#include <string>

#include "core/serial/byte_link.h"

namespace ag {

struct SerialOptions {
  int baud = 1000000;            // bits per second: a standard rate, 9600 to 4000000
  double write_timeout_s = 0.5;  // a write that cannot finish in this time fails
  bool Check() const;
};

// The termios speed constant for a baud rate, or 0 when the rate is not a standard one.
unsigned SerialSpeedConstant(int baud);
// The inverse: the baud rate of a termios speed constant, 0 if not one of the standard rates.
int BaudOfSpeedConstant(unsigned speed);

class SerialPort : public ByteLink {
 public:
  // Opens and configures the port; throws LinkError naming the path and the cause.
  SerialPort(const std::string& path, const SerialOptions& options = {});
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void Write(const std::uint8_t* data, std::size_t n) override;
  using ByteLink::Write;
  std::size_t Read(std::uint8_t* out, std::size_t max, double timeout_s) override;
  void DiscardInput() override;
  std::string Name() const override { return path_; }
  void Reopen() override;  // the same path and options
  int Baud() const { return options_.baud; }

 private:
  void Open();  // throws LinkError
  void Close();
  std::string path_;
  SerialOptions options_;
  int fd_ = -1;
};

// Reads/writes on a file descriptor with poll() timeouts; shared by the port and the pty device.
namespace fd_io {
void WriteAll(int fd, const std::uint8_t* data, std::size_t n, double timeout_s,
              const std::string& name);
std::size_t ReadSome(int fd, std::uint8_t* out, std::size_t max, double timeout_s,
                     const std::string& name);
}  // namespace fd_io

}  // namespace ag
