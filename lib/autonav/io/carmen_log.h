// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <istream>
#include <memory>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "autonav/core/laser_scan.h"

namespace autonav::io {

// One message of a CARMEN log. Only the member that `kind` names is meaningful; the reader
// reuses one message object so that streaming a long log does not allocate per line.
struct CarmenMessage {
  enum class Kind { kParam, kLaser, kOdometry, kTruePos };
  Kind kind = Kind::kParam;
  std::string type;  // FLASER, ROBOTLASER1, RAWLASER1, ODOM, TRUEPOS or PARAM
  int line = 0;      // where it was in the log
  std::string param_name;
  std::string param_value;
  core::LaserScan laser;
  core::OdometryReading odometry;
  core::TruePose true_pose;
};

// Streams the messages of a CARMEN log (one per line: `NAME fields... ipc_timestamp ipc_hostname
// logger_timestamp`). Reads FLASER, ROBOTLASER1, RAWLASER1, ODOM, TRUEPOS and PARAM; '#' comments,
// blank lines and other messages (RLASER, NEFF, SYNC, ...) are skipped and counted. A malformed
// line of a known message is a core::InputError naming the source and line, except a truncated
// last line (see truncated_line()).
//
// FLASER carries neither angles nor a maximum range: its n beams start at -90 degrees and are
// pi/(n-1) apart for odd n (181 beams: -90..+90 in 1 degree steps), pi/n for even n (180 beams:
// -90..+89, the convention of the Radish logs). Its maximum range is the last PARAM
// robot_front_laser_max, else 81.83 m (the no-echo reading of a SICK LMS in cm mode).
class CarmenLogReader {
 public:
  CarmenLogReader(std::istream& in, std::string source);

  // Reads the next known message into `message`; false at the end of the log.
  bool Next(CarmenMessage* message);

  const std::string& source() const { return source_; }
  int line() const { return line_; }
  long long skipped() const { return skipped_; }  // unknown-message lines
  // The line number of a malformed last line that lacked its newline (a log cut off mid-line),
  // which ends the log instead of failing; 0 when there was none.
  int truncated_line() const { return truncated_line_; }

 private:
  class Fields;
  bool Parse(const std::string& name, CarmenMessage* m);
  void ParseFlaser(const Fields& f, core::LaserScan* scan) const;
  void ParseLaser1(const Fields& f, bool robot, core::LaserScan* scan) const;
  [[noreturn]] void Fail(const std::string& what) const;

  std::istream& in_;
  std::string source_;
  int line_ = 0;
  long long skipped_ = 0;
  int truncated_line_ = 0;
  double front_laser_max_ = 81.83;
  std::string text_;
  std::vector<std::string_view> fields_;
};

// A log opened for streaming, plain or gzip-compressed (recognised by its content, whatever its
// name), or "-" for stdin. Throws core::IoError when it cannot be opened or its compressed data
// is corrupt. Compressed data that stops mid-stream (a truncated .gz) is not an error: the stream
// ends after its last whole line and truncated() says so.
class CarmenLogInput {
 public:
  explicit CarmenLogInput(const std::string& path);
  ~CarmenLogInput();
  CarmenLogInput(const CarmenLogInput&) = delete;
  CarmenLogInput& operator=(const CarmenLogInput&) = delete;

  std::istream& stream() { return stream_; }
  const std::string& name() const { return name_; }
  bool truncated() const;

 private:
  std::string name_;
  std::unique_ptr<std::streambuf> buffer_;
  std::istream stream_;
};

// The warning for a log that ended early, or "" when it did not: its compressed data stops after
// `lines` whole lines (`truncated_data`, CarmenLogInput::truncated), or its last line was cut off
// and dropped (`truncated_line`, CarmenLogReader::truncated_line). Everything before is used.
std::string LogEndWarning(const std::string& name, bool truncated_data, int lines,
                          int truncated_line);

// The beam spacing FLASER implies for n beams (see CarmenLogReader).
double FlaserAngularResolution(size_t beams);

// Writes CARMEN log lines. A scan whose beams match the FLASER convention is written as FLASER,
// any other geometry as ROBOTLASER1 (which states its angles and range), a scan without a pose
// as RAWLASER1. Numbers use core::FormatFixed: ranges with `range_decimals`, the rest with 6.
class CarmenLogWriter {
 public:
  explicit CarmenLogWriter(std::ostream& out, std::string host = "an-sim", int range_decimals = 3);

  void Comment(const std::string& text);
  void Param(const std::string& name, const std::string& value);
  void Laser(const core::LaserScan& scan);
  void Odometry(const core::OdometryReading& odometry);

 private:
  void Ranges(const core::LaserScan& scan);
  void Tail(double t);

  std::ostream& out_;
  std::string host_;
  int range_decimals_;
};

}  // namespace autonav::io
