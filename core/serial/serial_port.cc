#include "core/serial/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

namespace ag {
namespace {

std::string Errno() { return std::strerror(errno); }

int TimeoutMs(double timeout_s) {
  if (!(timeout_s > 0)) return 0;
  return static_cast<int>(std::ceil(std::min(timeout_s, 3600.0) * 1000.0));
}

}  // namespace

bool SerialOptions::Check() const {
  return SerialSpeedConstant(baud) != 0 && write_timeout_s > 0 && write_timeout_s <= 60;
}

unsigned SerialSpeedConstant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1152000:
      return B1152000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    case 2500000:
      return B2500000;
    case 3000000:
      return B3000000;
    case 3500000:
      return B3500000;
    case 4000000:
      return B4000000;
    default:
      return 0;
  }
}

int BaudOfSpeedConstant(unsigned speed) {
  for (int baud : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 576000, 921600,
                   1000000, 1152000, 1500000, 2000000, 2500000, 3000000, 3500000, 4000000})
    if (SerialSpeedConstant(baud) == speed) return baud;
  return 0;
}

SerialPort::SerialPort(const std::string& path, const SerialOptions& options)
    : path_(path), options_(options) {
  Open();
}

void SerialPort::Reopen() {
  Close();
  Open();
}

void SerialPort::Open() {
  const std::string& path = path_;
  const SerialOptions& options = options_;
  const unsigned speed = SerialSpeedConstant(options.baud);
  if (speed == 0)
    throw LinkError("serial port " + path + ": baud rate " + std::to_string(options.baud) +
                    " is not a standard rate (9600, 19200, 38400, 57600, 115200, 230400, "
                    "460800, 500000, 576000, 921600, 1000000, ... 4000000)");
  if (!options.Check())
    throw LinkError("serial port " + path + ": write timeout must be in (0, 60] s");
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    std::string hint;
    if (e == ENOENT) hint = " (is the adapter plugged in? ls /dev/ttyUSB* /dev/ttyACM*)";
    if (e == EACCES) hint = " (add the user to the dialout group)";
    throw LinkError("serial port " + path + ": cannot open: " + std::strerror(e) + hint);
  }
  auto fail = [&](const std::string& what) {
    const std::string msg = "serial port " + path + ": " + what;
    ::close(fd_);
    fd_ = -1;
    throw LinkError(msg);
  };
  if (!::isatty(fd_)) fail("not a terminal device");
  if (::ioctl(fd_, TIOCEXCL) != 0) fail("cannot get exclusive access: " + Errno());
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) fail("cannot read its settings: " + Errno());
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0)
    fail("baud rate " + std::to_string(options.baud) + " refused: " + Errno());
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0)
    fail("cannot set baud rate " + std::to_string(options.baud) + ": " + Errno());
  ::tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() { Close(); }

void SerialPort::Close() {
  if (fd_ < 0) return;
  ::ioctl(fd_, TIOCNXCL);  // exclusivity outlives the descriptor while others hold the terminal
  ::close(fd_);
  fd_ = -1;
}

void SerialPort::Write(const std::uint8_t* data, std::size_t n) {
  fd_io::WriteAll(fd_, data, n, options_.write_timeout_s, "serial port " + path_);
}

std::size_t SerialPort::Read(std::uint8_t* out, std::size_t max, double timeout_s) {
  return fd_io::ReadSome(fd_, out, max, timeout_s, "serial port " + path_);
}

void SerialPort::DiscardInput() { ::tcflush(fd_, TCIFLUSH); }

namespace fd_io {

void WriteAll(int fd, const std::uint8_t* data, std::size_t n, double timeout_s,
              const std::string& name) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, data + done, n - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && (errno == EIO || errno == ENXIO || errno == ENODEV || errno == EPIPE))
      throw LinkError(name + ": device gone (" + Errno() + ")");  // unplugged, or a pty closed
    if (w < 0 && errno != EAGAIN && errno != EINTR)
      throw LinkError(name + ": write failed: " + Errno());
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0)
      throw LinkError(name + ": write timed out after " + std::to_string(done) + " of " +
                      std::to_string(n) + " bytes");
    pollfd p{fd, POLLOUT, 0};
    ::poll(&p, 1, TimeoutMs(left));
    if (p.revents & (POLLERR | POLLNVAL)) throw LinkError(name + ": device gone");
  }
}

std::size_t ReadSome(int fd, std::uint8_t* out, std::size_t max, double timeout_s,
                     const std::string& name) {
  if (max == 0) return 0;
  pollfd p{fd, POLLIN, 0};
  int r;
  do {
    r = ::poll(&p, 1, TimeoutMs(timeout_s));
  } while (r < 0 && errno == EINTR);
  if (r < 0) throw LinkError(name + ": poll failed: " + Errno());
  if (r == 0) return 0;
  if (p.revents & POLLNVAL) throw LinkError(name + ": device gone (closed)");
  const ssize_t got = ::read(fd, out, max);
  if (got > 0) return static_cast<std::size_t>(got);
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // A hang-up, EIO (the other end of a pty closed) or end of file: the device is gone.
  throw LinkError(name + ": device gone (" + (got == 0 ? std::string("hang-up") : Errno()) + ")");
}

}  // namespace fd_io
}  // namespace ag
