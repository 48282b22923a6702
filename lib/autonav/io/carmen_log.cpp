// SPDX-License-Identifier: MIT
#include "autonav/io/carmen_log.h"
#include "autonav/io/files.h"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <ostream>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::io {
namespace {

// The largest beam or remission count a line may declare; guards against absurd allocations.
constexpr long long kMaxCount = 1000000;

// A read buffer over zlib's gz* API, which reads plain files unchanged and gzip data inflated.
// Errors are thrown from underflow(); the owning istream rethrows them (badbit in exceptions()).
class GzBuffer : public std::streambuf {
 public:
  GzBuffer(gzFile file, std::string name) : file_(file), name_(std::move(name)), data_(1 << 16) {
    gzbuffer(file_, 1 << 17);
  }
  ~GzBuffer() override { gzclose(file_); }

  bool truncated() const { return truncated_; }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    if (truncated_) return traits_type::eof();
    int n = gzread(file_, data_.data(), static_cast<unsigned>(data_.size()));
    int err = Z_OK;
    const char* message = gzerror(file_, &err);
    if (n >= 0 && err == Z_BUF_ERROR) {
      // The compressed data stops mid-stream (a download or copy cut short): what came before is
      // good, so the log ends at the last whole line instead of failing; the rest of a line cut
      // in two could parse as wrong numbers.
      truncated_ = true;
      while (n > 0 && data_[n - 1] != '\n') --n;
    } else if (n < 0 || (err != Z_OK && err != Z_STREAM_END)) {
      std::string what = err == Z_ERRNO ? std::strerror(errno) : message;
      // zlib starts its message with the path it opened ("<fd:3>" for stdin).
      size_t colon = what.find(": ");
      if (colon != std::string::npos &&
          (what.rfind(name_ + ": ", 0) == 0 || what.rfind("<fd:", 0) == 0)) {
        what.erase(0, colon + 2);
      }
      throw core::IoError(name_, "cannot read: " + what);
    }
    if (n == 0) return traits_type::eof();
    setg(data_.data(), data_.data(), data_.data() + n);
    return traits_type::to_int_type(*gptr());
  }

 private:
  gzFile file_;
  std::string name_;
  std::vector<char> data_;
  bool truncated_ = false;
};

// Splits at blanks (spaces and tabs) into views of `text`.
void SplitFields(const std::string& text, std::vector<std::string_view>* fields) {
  fields->clear();
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    const char* start = p;
    while (p < end && *p != ' ' && *p != '\t') ++p;
    if (p > start) fields->emplace_back(start, static_cast<size_t>(p - start));
  }
}

}  // namespace

std::string LogEndWarning(const std::string& name, bool truncated_data, int lines,
                          int truncated_line) {
  if (truncated_data)
    return name + ":" + std::to_string(lines + 1) +
           ": the compressed data ends here (a truncated .gz); the lines before it are used";
  if (truncated_line > 0)
    return name + ":" + std::to_string(truncated_line) + ": the last line is cut off; ignored";
  return "";
}

double FlaserAngularResolution(size_t beams) {
  if (beams < 2) return std::numbers::pi;
  return std::numbers::pi / static_cast<double>(beams % 2 == 1 ? beams - 1 : beams);
}

CarmenLogReader::CarmenLogReader(std::istream& in, std::string source)
    : in_(in), source_(std::move(source)) {}

void CarmenLogReader::Fail(const std::string& what) const {
  throw core::InputError(source_, line_, what);
}

bool CarmenLogReader::Next(CarmenMessage* message) {
  while (ReadLine(in_, &text_, source_, line_ + 1)) {
    ++line_;
    if (!text_.empty() && text_.back() == '\r') text_.pop_back();
    SplitFields(text_, &fields_);
    if (fields_.empty() || fields_[0].front() == '#') continue;
    std::string name(fields_[0]);
    bool parsed;
    try {
      parsed = Parse(name, message);
    } catch (const core::InputError&) {
      // A malformed last line without its newline is a log cut off mid-write (a crashed logger, a
      // full disk): everything before it is good, so the log ends here instead of failing.
      if (!in_.eof()) throw;
      truncated_line_ = line_;
      return false;
    }
    if (parsed) {
      message->type = name;
      message->line = line_;
      return true;
    }
    ++skipped_;
  }
  if (in_.bad()) throw core::IoError(source_, "read error");
  return false;
}

// The fields of one line, read by position with errors that name the message and field.
class CarmenLogReader::Fields {
 public:
  Fields(const CarmenLogReader& reader, const std::string& name) : r_(reader), name_(name) {}

  void Need(size_t count, const std::string& layout) const {
    const size_t have = r_.fields_.size();
    if (have < count) {
      r_.Fail(name_ + ": " + std::to_string(have - 1) + " fields, expected at least " +
              std::to_string(count - 1) + " (" + layout + ")");
    }
  }
  // A line whose count disagrees with its readings would shift every later field (timestamps
  // read from ranges, a map of the wrong size): the fields after position `fixed` must be
  // exactly `bare`, or `bare` + 2 where the logger added its host and timestamp.
  void Exactly(size_t fixed, size_t bare, const std::string& what) const {
    const size_t have = r_.fields_.size();
    if (have == fixed + bare || have == fixed + bare + 2) return;
    const long after = static_cast<long>(have) - static_cast<long>(fixed);
    r_.Fail(name_ + ": " + std::to_string(after) + " fields after " + what + ", expected " +
            std::to_string(bare) + " or " + std::to_string(bare + 2) +
            " (with host and logger timestamp): a count disagrees with its readings");
  }
  double Number(size_t k) const {
    const std::string_view f = r_.fields_[k];
    double v = 0;
    auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    // from_chars calls an underflow (a subnormal such as 1e-320) out of range; it is a number.
    if (ec == std::errc::result_out_of_range && core::ParseDouble(std::string(f), &v)) return v;
    if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v)) {
      r_.Fail(name_ + ": field " + std::to_string(k) + " is not a number: '" + std::string(f) +
              "'");
    }
    return v;
  }
  size_t Count(size_t k) const {
    double v = Number(k);
    if (v < 0 || v > kMaxCount || v != std::floor(v)) {
      r_.Fail(name_ + ": field " + std::to_string(k) + " is not a count: '" +
              std::string(r_.fields_[k]) + "'");
    }
    return static_cast<size_t>(v);
  }
  core::Pose2 Pose(size_t k) const { return {Number(k), Number(k + 1), Number(k + 2)}; }
  void Ranges(size_t first, size_t n, core::LaserScan* s) const {
    s->ranges.resize(n);
    for (size_t k = 0; k < n; ++k) s->ranges[k] = Number(first + k);
  }

 private:
  const CarmenLogReader& r_;
  const std::string& name_;
};

bool CarmenLogReader::Parse(const std::string& name, CarmenMessage* m) {
  const Fields f(*this, name);
  if (name == "PARAM") {
    f.Need(3, "name value");
    m->kind = CarmenMessage::Kind::kParam;
    m->param_name = fields_[1];
    m->param_value = fields_[2];
    double v;
    if (m->param_name == "robot_front_laser_max" && core::ParseDouble(m->param_value, &v) &&
        v > 0) {
      front_laser_max_ = v;
    }
    return true;
  }
  if (name == "ODOM") {
    f.Need(8, "x y theta tv rv accel timestamp");
    m->kind = CarmenMessage::Kind::kOdometry;
    m->odometry = {f.Number(7), f.Pose(1), f.Number(4), f.Number(5), f.Number(6)};
    return true;
  }
  if (name == "TRUEPOS") {
    f.Need(8, "true pose, odometry pose, timestamp");
    m->kind = CarmenMessage::Kind::kTruePos;
    m->true_pose = {f.Number(7), f.Pose(1), f.Pose(4)};
    return true;
  }
  if (name == "FLASER") {
    ParseFlaser(f, &m->laser);
  } else if (name == "ROBOTLASER1" || name == "RAWLASER1") {
    ParseLaser1(f, name == "ROBOTLASER1", &m->laser);
  } else {
    return false;
  }
  m->kind = CarmenMessage::Kind::kLaser;
  return true;
}

// FLASER n ranges... x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
void CarmenLogReader::ParseFlaser(const Fields& f, core::LaserScan* s) const {
  f.Need(2, "num_readings");
  const size_t n = f.Count(1);
  f.Need(2 + n + 7, std::to_string(n) + " ranges, laser pose, odometry pose, timestamp");
  f.Exactly(2 + n, 7, "the " + std::to_string(n) + " readings");
  f.Ranges(2, n, s);
  s->start_angle = -std::numbers::pi / 2;
  s->angular_resolution = FlaserAngularResolution(n);
  s->fov = n > 0 ? (n - 1) * s->angular_resolution : 0;
  s->max_range = front_laser_max_;
  s->has_pose = true;
  s->laser_pose = f.Pose(2 + n);
  s->robot_pose = f.Pose(5 + n);
  s->tv = s->rv = 0;
  s->t = f.Number(8 + n);
}

// ROBOTLASER1 / RAWLASER1 type start fov resolution max accuracy remission_mode n ranges...
// m remissions... then ROBOTLASER1: laser pose, robot pose, tv rv forward side turn; timestamp.
void CarmenLogReader::ParseLaser1(const Fields& f, bool robot, core::LaserScan* s) const {
  f.Need(9, "laser_type start_angle fov resolution max_range accuracy remission_mode n");
  const size_t n = f.Count(8);
  f.Need(10 + n, std::to_string(n) + " ranges, num_remissions");
  const size_t k = 10 + n + f.Count(9 + n);  // the first field after the remissions
  f.Need(k + (robot ? 12 : 1),
         robot ? "laser pose, robot pose, tv rv forward side turn, timestamp" : "timestamp");
  f.Exactly(k, robot ? 12 : 1, "the " + std::to_string(n) + " readings and their remissions");
  s->start_angle = f.Number(2);
  s->fov = f.Number(3);
  s->angular_resolution = f.Number(4);
  s->max_range = f.Number(5);
  s->accuracy = f.Number(6);
  f.Ranges(9, n, s);
  s->has_pose = robot;
  s->laser_pose = robot ? f.Pose(k) : core::Pose2{};
  s->robot_pose = robot ? f.Pose(k + 3) : core::Pose2{};
  s->tv = robot ? f.Number(k + 6) : 0;
  s->rv = robot ? f.Number(k + 7) : 0;
  s->t = f.Number(robot ? k + 11 : k);
}

CarmenLogInput::CarmenLogInput(const std::string& path) : name_(InputName(path)), stream_(nullptr) {
  gzFile file = nullptr;
  if (path == "-") {
    int fd = dup(STDIN_FILENO);
    if (fd >= 0) file = gzdopen(fd, "rb");
    if (file == nullptr && fd >= 0) close(fd);
  } else {
    file = gzopen(path.c_str(), "rb");
  }
  if (file == nullptr) {
    throw core::IoError(name_, std::string("cannot open: ") +
                                   (errno != 0 ? std::strerror(errno) : "out of memory"));
  }
  buffer_ = std::make_unique<GzBuffer>(file, name_);
  stream_.rdbuf(buffer_.get());
  stream_.exceptions(std::ios::badbit);
}

CarmenLogInput::~CarmenLogInput() = default;

bool CarmenLogInput::truncated() const {
  return static_cast<const GzBuffer*>(buffer_.get())->truncated();
}

CarmenLogWriter::CarmenLogWriter(std::ostream& out, std::string host, int range_decimals)
    : out_(out), host_(std::move(host)), range_decimals_(range_decimals) {}

void CarmenLogWriter::Comment(const std::string& text) {
  out_ << "# " << core::EscapeControl(text) << "\n";
}

void CarmenLogWriter::Param(const std::string& name, const std::string& value) {
  out_ << "PARAM " << name << " " << value << " " << host_ << " 0\n";
}

void CarmenLogWriter::Ranges(const core::LaserScan& scan) {
  out_ << scan.ranges.size();
  for (double r : scan.ranges) out_ << " " << core::FormatFixed(r, range_decimals_);
}

void CarmenLogWriter::Tail(double t) {
  std::string ts = core::FormatFixed(t);
  out_ << " " << ts << " " << host_ << " " << ts << "\n";
}

void CarmenLogWriter::Laser(const core::LaserScan& scan) {
  using core::FormatFixed;
  auto pose = [&](const core::Pose2& p) {
    out_ << " " << FormatFixed(p.x) << " " << FormatFixed(p.y) << " " << FormatFixed(p.theta);
  };
  const size_t n = scan.ranges.size();
  const bool flaser = scan.has_pose && std::abs(scan.start_angle + std::numbers::pi / 2) < 1e-9 &&
                      std::abs(scan.angular_resolution - FlaserAngularResolution(n)) < 1e-12;
  if (flaser) {
    out_ << "FLASER ";
    Ranges(scan);
    pose(scan.laser_pose);
    pose(scan.robot_pose);
    Tail(scan.t);
    return;
  }
  out_ << (scan.has_pose ? "ROBOTLASER1" : "RAWLASER1") << " 0 " << FormatFixed(scan.start_angle)
       << " " << FormatFixed(scan.fov) << " " << FormatFixed(scan.angular_resolution, 9) << " "
       << FormatFixed(scan.max_range) << " " << FormatFixed(scan.accuracy) << " 0 ";
  Ranges(scan);
  out_ << " 0";  // no remissions
  if (scan.has_pose) {
    pose(scan.laser_pose);
    pose(scan.robot_pose);
    out_ << " " << FormatFixed(scan.tv) << " " << FormatFixed(scan.rv) << " 0 0 0";
  }
  Tail(scan.t);
}

void CarmenLogWriter::Odometry(const core::OdometryReading& o) {
  using core::FormatFixed;
  out_ << "ODOM " << FormatFixed(o.pose.x) << " " << FormatFixed(o.pose.y) << " "
       << FormatFixed(o.pose.theta) << " " << FormatFixed(o.tv) << " " << FormatFixed(o.rv) << " "
       << FormatFixed(o.accel);
  Tail(o.t);
}

}  // namespace autonav::io
