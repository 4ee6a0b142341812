// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file log_reader.h
/// Device logs from files (docs/formats.md, "Device logs"): IMU samples, star frames and clock
/// pairs as text tables, and what turns them into a session (importLogs): the link frames a
/// device would have sent, in a recording that `starcal-cli replay` and the workbench run.
///
/// A table is a header line of `name[unit]` tokens, then one record per line. Fields are
/// separated by blanks, tabs, commas or semicolons; '#' and '%' start a comment line. Files
/// without a header line (KF-GINS, PSINS) are read with a named layout or a column map (the
/// header line given on the command line). Times are parsed exactly into integer nanoseconds.
/// Errors are InputError "FILE:LINE:COLUMN: expected FIELD ..., got '...'".
/// Plain C++20, no Qt.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "attitude.h"
#include "receiver/recording.h"
#include "scenario.h"

namespace starcal::live {

/// Limits of a log import (docs/formats.md, "Limits"): the logs are read line by line and what is
/// held is bounded; reaching a limit is an InputError naming the file and the line.
inline constexpr std::size_t kMaxLogLineBytes = 65536;      ///< one line of any log
inline constexpr std::size_t kMaxImuLogSamples = 1u << 24;  ///< 16.8 M: a day at 194 Hz
inline constexpr std::size_t kMaxStarLogLines = 1u << 24;   ///< star, spot or attitude lines
inline constexpr std::size_t kMaxClockLogPairs = 1u << 22;  ///< 4.2 M: 48 days at 1 Hz
inline constexpr double kMaxImuLogValue = 1e6;              ///< |value| in SI units (rad, m/s, rad/s, m/s^2)
/// Stars of one frame: what one STAR_LIST frame carries (docs/protocol.md).
inline constexpr std::size_t kMaxStarsPerLogFrame = 1724;

/// The clock a log's times are on, from the unit of its time column.
enum class LogClock : std::uint8_t {
  Device,  ///< s, ms, us, ns of the device's own clock (any epoch)
  Gps,     ///< gps_s: GPS time, s since 1980-01-06T00:00:00 GPS
  Tai,     ///< tai_s: TAI, s since 1970-01-01T00:00:00 TAI
};

/// A device axis map: C_m_dev (or C_s_dev), v_m = C * v_dev. Parsed from
///   - a name: "rfu" (identity: x right, y forward, z up, StarCal's m), "frd" or "ned" (x forward,
///     y right, z down, KF-GINS), "flu" (x forward, y left, z up);
///   - a signed permutation "y,x,-z": m_x = dev_y, m_y = dev_x, m_z = -dev_z;
///   - nine numbers, C row by row ("0,1,0, 1,0,0, 0,0,-1"); orthonormal to 1e-6 with det +1.
/// A mirror (det -1) is refused: no rotation takes a right-handed device frame into it.
/// what names the option in errors (e.g. "--imu-axes").
Mat3 parseAxisMap(const std::string& spec, const std::string& what);

struct ImuLogOptions {
  /// "auto" (a header line, else a 7-column KF-GINS or PSINS file told apart by which column
  /// is the time), "starcal" (header line required), "kf-gins", "psins".
  std::string format = "auto";
  /// Column map: a header line for a file that has none (or whose own header is not StarCal's:
  /// leading non-numeric lines are then skipped). Empty: the file's header or the format's layout.
  std::string columns;
  /// C_m_dev; unset: the layout's own (KF-GINS: frd, else identity).
  std::optional<Mat3> axes;
};

struct ImuLog {
  std::string file;
  std::string layout;  ///< the header line used (as parsed), for the report
  std::string format;  ///< "starcal", "kf-gins", "psins", "columns"
  LogClock clock = LogClock::Device;
  bool rates = false;  ///< the file had rates and specific force (converted to increments)
  Mat3 axes = Mat3::Identity();
  std::int64_t periodNs = 0;  ///< median sample interval
  int weekRollovers = 0;      ///< device times that fell back by a GPS week (seconds of week, KF-GINS): unwrapped
  struct Sample {
    std::int64_t t_ns = 0;       ///< end of the interval, on the log's clock
    Vec3 dtheta = Vec3::Zero();  ///< rad, frame m (axis map applied)
    Vec3 dvel = Vec3::Zero();    ///< m/s, frame m
    std::uint32_t status = 0;
  };
  std::vector<Sample> samples;
};
ImuLog readImuLog(const std::string& path, const ImuLogOptions& opt = {});

/// An IMU log read sample by sample, for logs too long to hold (starcal-cli noise: 8 h at
/// 200 Hz). The same layouts, axis maps and errors as readImuLog (which reads through it); the
/// file is read in 1 MB chunks. info() is the log without samples (periodNs 0).
class ImuLogStream {
 public:
  /// Opens the file and resolves its layout. requireIncreasingTimes: a time at or before the
  /// previous sample's is an error (readImuLog); false: it is delivered (noise analysis reports
  /// clock jumps itself).
  explicit ImuLogStream(const std::string& path, const ImuLogOptions& opt = {}, bool requireIncreasingTimes = true);
  ~ImuLogStream();
  ImuLogStream(const ImuLogStream&) = delete;
  ImuLogStream& operator=(const ImuLogStream&) = delete;
  struct Sample {
    std::int64_t t_ns = 0;  ///< on the log's clock
    /// Frame m (axis map applied): increments dtheta (rad) and dv (m/s), or, when info().rates,
    /// the rates (rad/s) and specific force (m/s^2) as the file has them.
    Vec3 a = Vec3::Zero(), b = Vec3::Zero();
    std::uint32_t status = 0;
    std::size_t line = 0;  ///< 1-based line in the file
  };
  /// The next sample; false at the end of the file. InputError for a bad line.
  bool next(Sample& s);
  const ImuLog& info() const;
  std::uint64_t bytesRead() const;  ///< of the file, for progress
  std::uint64_t fileSize() const;
  /// An upper bound on the samples: the lines of the file (a pass over it of its own).
  std::uint64_t maxSamples() const;
  /// The text of the line of the sample next() delivered last (without its end of line).
  const std::string& lineText() const;
  /// A sample line of this log (lineText()) with its six values (dtheta_x..dv_z, or gyro_x..accel_z
  /// when info().rates) replaced by a and b, given as next() delivers them (frame m, SI): through the
  /// axis map back to the log's axes and the columns' units, each written as the shortest text that
  /// reads back as the same double. The time, status, skipped columns and separators stay as they are
  /// (`starcal-cli compensate`).
  std::string withValues(const std::string& line, const Vec3& a, const Vec3& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

/// One star (or unidentified spot) of a star frame.
struct LogStar {
  std::uint8_t code = 0;     ///< protocol catalogue code: 0 none (a spot), 1 HIP, 2 HR, 3 TYC, 255 row
  std::uint32_t id = 0;      ///< catalogue number (code 0: a track id or 0)
  Vec3 u_s = Vec3::UnitZ();  ///< unit, frame s (axis map applied)
  double sigma = 0.0;        ///< rad, 1-sigma per axis (0: the session's fallback)
  double magnitude = 0.0;    ///< NaN when the log has none
};
struct LogStarFrame {
  std::int64_t t_ns = 0;  ///< mid-exposure, on the log's clock
  std::vector<LogStar> stars;
  std::size_t line = 0;  ///< its first line in the file (for messages)
};
/// One attitude record of a tracker that outputs attitude (the log-line STAR_ATTITUDE).
struct LogAttitude {
  std::int64_t t_ns = 0;          ///< mid-exposure, on the log's clock
  Quat q_c_s = Quat::Identity();  ///< C_c_s (axis map applied: s is StarCal's sensor frame)
  Mat3 cov = Mat3::Zero();        ///< rad^2, attitude error e in s (C_s_c(meas) = Exp([e x]) C_s_c(true))
  std::uint8_t frame = 1;         ///< reference frame c: 0 simple-inertial, 1 GCRS (link attitude_frame)
  std::uint16_t stars = 0;        ///< stars in the solution, 0 = unknown
  std::size_t line = 0;           ///< its line in the file (for messages)
};
struct StarLogOptions {
  std::string columns;       ///< column map, as for the IMU
  std::optional<Mat3> axes;  ///< C_s_dev; unset: identity
};
struct StarLog {
  std::string file, layout;
  LogClock clock = LogClock::Device;
  Mat3 axes = Mat3::Identity();
  std::vector<LogStarFrame> frames;
  std::uint64_t stars = 0, spots = 0;  ///< identified stars and unidentified spots
  /// Attitude records instead of star frames (a header with q_w q_x q_y q_z): then frames is empty.
  std::vector<LogAttitude> attitudes;
  int weekRollovers = 0;  ///< as ImuLog::weekRollovers
};
/// Star frames: lines with the same time form one frame (times must not decrease). A file whose
/// header has q_w q_x q_y q_z instead of code/id/u_* holds attitude records (docs/formats.md,
/// "Attitude records"): t, the quaternion C_c_s, its covariance (c_xx c_xy c_xz c_yy c_yz c_zz
/// in rad2 or arcsec2) or sigmas (sigma_x sigma_y sigma_z, an angle unit), and optionally the
/// frame (gcrs | simple-inertial, default gcrs) and the stars used.
StarLog readStarLog(const std::string& path, const StarLogOptions& opt = {});

/// Clock pairs: device time against TAI (tai[s]), GPS (gps[s]) or UTC (utc[iso]); optional
/// accuracy and the clock they relate (imu, stars, both; default both).
struct ClockPair {
  std::int64_t device_ns = 0;
  std::int64_t tai_ns = 0;  ///< since 1970-01-01 TAI
  std::uint32_t accuracy_ns = 0xFFFFFFFFu;
  enum class Clock : std::uint8_t { Both, Imu, Stars } clock = Clock::Both;
};
struct ClockLog {
  std::string file, layout;
  std::vector<ClockPair> pairs;
  int weekRollovers = 0;  ///< as ImuLog::weekRollovers (the device column)
};
ClockLog readClockLog(const std::string& path);

/// What importLogs needs: the three files, their layouts and axis maps, and the scenario.
struct ImportOptions {
  std::string imuFile, starFile, syncFile;  ///< syncFile may be empty
  ImuLogOptions imu;
  StarLogOptions stars;
  std::int64_t starOffsetNs = 0;  ///< added to every star time (a known tracker latency, sign: + later)
};
struct ImportSummary {
  std::uint64_t imuSamples = 0, starFrames = 0, stars = 0, spots = 0, clockPairs = 0, frames = 0;
  std::uint64_t attitudes = 0;  ///< attitude records (a tracker that outputs attitude)
  int weekRollovers = 0;        ///< GPS week rollovers unwrapped, all logs (docs/formats.md)
  std::string imuFormat, imuLayout, starLayout, clockLayout;
  bool imuRates = false;
  double imuPeriodS = 0.0, durationS = 0.0;
  Mat3 imuAxes = Mat3::Identity(), starAxes = Mat3::Identity();
  nlohmann::json toJson() const;
};
/// A session made from logs: the recording header (scenario, live options, "import" with the
/// summary) and its records, in time order, as a device on one link would have sent them.
struct ImportedSession {
  nlohmann::json header;
  std::vector<Record> records;
  ImportSummary summary;
};
/// Reads the logs and builds the frames: IMU_INCREMENTS (10 samples per frame) from source 1,
/// STAR_LIST from source 1 (or source 2 when the clock pairs relate a star clock of its own),
/// TIME_SYNC per clock pair. The sc is the scenario the receiver uses (site, epoch, sensor, plan).
ImportedSession importLogs(const ImportOptions& opt, const Scenario& sc);
/// importLogs, then writes the recording (InputError when out exists). For the workbench's
/// "Device log..." source: the recording then replays like any other.
ImportSummary importLogsToRecording(const ImportOptions& opt, const Scenario& sc, const std::string& out);

}  // namespace starcal::live
