// The NMEA gateway's inputs: a UDP socket bound to a unicast IPv4 address and port (IEC
// 61162-450 datagrams) or a serial device opened with termios (raw, 8N1), and the splitting of a
// serial byte stream into lines.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace sas::cli {

/// An owned file descriptor, closed on destruction.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd = -1) : fd_(fd) {}
  ~FileDescriptor();
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FileDescriptor& operator=(FileDescriptor&& other) noexcept;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

struct UdpEndpoint {
  std::string address;  ///< dotted IPv4, unicast
  std::uint16_t port = 0;
};

/// "A.B.C.D:PORT". Throws sas::InputError naming the value: not an IPv4 address, a port not in
/// 1..65535, a multicast address (joining 450 transmission groups is not supported yet).
UdpEndpoint parse_udp_endpoint(const std::string& text);

/// A non-blocking UDP socket bound to `endpoint`. Throws sas::InputError naming the address and
/// the system error.
FileDescriptor open_udp(const UdpEndpoint& endpoint);

/// Opens `device` non-blocking, raw, 8 data bits, no parity, 1 stop bit at `baud` (4800, 9600,
/// 19200, 38400, 57600 or 115200). Throws sas::InputError naming the device or the baud rate.
FileDescriptor open_serial(const std::string& device, int baud);

/// Cuts a byte stream into lines at LF (a CR before it is dropped by the sentence parser).
/// A line longer than `max_line` without LF is dropped up to the next LF and counted.
class LineSplitter {
 public:
  explicit LineSplitter(std::size_t max_line = 1024) : max_line_(max_line) {}
  void feed(std::string_view bytes, const std::function<void(std::string_view)>& on_line);
  std::uint64_t overlong_lines() const { return overlong_; }

 private:
  std::size_t max_line_;
  std::string pending_;
  bool discarding_ = false;
  std::uint64_t overlong_ = 0;
};

}  // namespace sas::cli
