// SPDX-License-Identifier: GPL-3.0-or-later
#include "logs/log_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include <erfa.h>
#include <Eigen/Cholesky>

#include "error.h"
#include "link/link_codec.h"
#include "link/link_protocol.h"
#include "receiver/live_pipeline.h"
#include "receiver/time_sync.h"
#include "sky/observe.h"

namespace starcal::live {

namespace lk = starcal::link;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegR = kPi / 180.0;
constexpr double kArcsecR = kDegR / 3600.0;
constexpr double kG0 = 9.80665;
__extension__ typedef __int128 i128;

struct Field {
  std::string text;
  int col = 0;  // 1-based
};

/// Splits a line at blanks, tabs, commas and semicolons, remembering where each field starts.
std::vector<Field> split(const std::string& line) {
  std::vector<Field> out;
  std::size_t i = 0;
  const auto sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t s = i;
    while (i < line.size() && !sep(line[i])) ++i;
    out.push_back({line.substr(s, i - s), static_cast<int>(s) + 1});
  }
  return out;
}

bool isComment(const std::string& line) {
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == '\r') continue;
    return c == '#' || c == '%';
  }
  return true;  // blank
}

[[noreturn]] void fail(const std::string& file, std::size_t line, int col, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
}

/// Refuses line once `held` items reached the limit `max` of one import (docs/formats.md, "Limits").
void checkLimit(std::size_t held, std::size_t max, const std::string& file, std::size_t line, const char* what) {
  if (held >= max)
    fail(file, line, 1,
         "more than " + std::to_string(max) + " " + what +
             ": the limit of one import (docs/formats.md, \"Limits\"); split the log");
}

bool parseDouble(const std::string& s, double& v) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

bool isNumber(const std::string& s) {
  double v;
  return parseDouble(s, v);
}

/// What parseTimeNs found.
enum class TimeParse { Ok, Bad, Range };

/// Decimal text "[+-]digits[.digits][e[+-]digits]" (nothing else: "999e" and "1e0junk" are not
/// numbers) in unit `scale` ns per unit to integer ns: exact for plain decimals (rounded to the
/// nearest ns), through double with an exponent. Range: beyond +-kMaxAbsTimeNs (126 years), so
/// that every difference and every sum with an offset of two log times fits an int64 (a 30-digit
/// time or one near 2^63 was signed overflow before).
TimeParse parseTimeNs(const std::string& s, std::int64_t scale, std::int64_t& out) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  bool neg = false;
  if (i < n && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
  i128 whole = 0, frac = 0, p10 = 1;
  int digits = 0, fracDigits = 0;
  bool big = false;
  for (; i < n && s[i] >= '0' && s[i] <= '9'; ++i, ++digits) {
    whole = whole * 10 + (s[i] - '0');
    if (whole > static_cast<i128>(1'000'000'000'000'000'000LL) * 100) big = true, whole /= 10;  // saturate
  }
  if (i < n && s[i] == '.') {
    for (++i; i < n && s[i] >= '0' && s[i] <= '9'; ++i, ++digits)
      if (fracDigits < 24) {
        frac = frac * 10 + (s[i] - '0');
        p10 *= 10;
        ++fracDigits;
      }
  }
  if (digits == 0) return TimeParse::Bad;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < n && (s[j] == '+' || s[j] == '-')) ++j;
    const std::size_t expStart = j;
    while (j < n && s[j] >= '0' && s[j] <= '9') ++j;
    if (j == expStart || j != n) return TimeParse::Bad;
    double v = 0;
    const char* b = s.data() + (s[0] == '+' ? 1 : 0);
    const auto r = std::from_chars(b, s.data() + n, v);
    if (r.ptr != s.data() + n) return TimeParse::Bad;
    if (r.ec != std::errc() || !std::isfinite(v)) return TimeParse::Range;
    const double ns = v * static_cast<double>(scale);
    if (!(std::fabs(ns) <= static_cast<double>(kMaxAbsTimeNs))) return TimeParse::Range;
    out = static_cast<std::int64_t>(std::llround(ns));
    return TimeParse::Ok;
  }
  if (i != n) return TimeParse::Bad;
  if (big) return TimeParse::Range;
  // whole < 1e20, scale <= 1e9, frac < 1e24: every product below fits an i128 (1.7e38).
  i128 q = whole * scale;
  if (fracDigits > 0) {
    const i128 num = frac * scale;
    i128 f = num / p10;
    if ((num % p10) * 2 >= p10) ++f;
    q += f;
  }
  if (q > static_cast<i128>(kMaxAbsTimeNs)) return TimeParse::Range;
  out = static_cast<std::int64_t>(neg ? -q : q);
  return TimeParse::Ok;
}

/// The message of a time that parseTimeNs refused.
std::string timeError(TimeParse r, const char* what, const std::string& text) {
  return r == TimeParse::Range ? std::string(what) + " '" + text + "' is beyond +-126 years (expected |t| <= 4e9 s)"
                               : std::string("expected ") + what + " (a number), got '" + text + "'";
}

/// One header token: name[unit].
struct Column {
  std::string name, unit;
  int col = 0;
};

std::vector<Column> parseHeader(const std::vector<Field>& fs, const std::string& file, std::size_t line) {
  std::vector<Column> out;
  for (const Field& f : fs) {
    Column c;
    c.col = f.col;
    const auto lb = f.text.find('[');
    if (lb == std::string::npos) {
      c.name = f.text;
    } else {
      if (f.text.back() != ']' || lb == 0)
        fail(file, line, f.col, "expected a column name[unit], got '" + f.text + "'");
      c.name = f.text.substr(0, lb);
      c.unit = f.text.substr(lb + 1, f.text.size() - lb - 2);
    }
    std::transform(c.name.begin(), c.name.end(), c.name.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (c.name == "-") c.name = "skip";
    out.push_back(c);
  }
  return out;
}

/// Time units: ns per unit and the clock.
bool timeUnit(const std::string& u, std::int64_t& scale, LogClock& clock) {
  clock = LogClock::Device;
  if (u == "s")
    scale = 1'000'000'000;
  else if (u == "ms")
    scale = 1'000'000;
  else if (u == "us")
    scale = 1'000;
  else if (u == "ns")
    scale = 1;
  else if (u == "gps_s") {
    scale = 1'000'000'000;
    clock = LogClock::Gps;
  } else if (u == "tai_s") {
    scale = 1'000'000'000;
    clock = LogClock::Tai;
  } else
    return false;
  return true;
}
constexpr const char* kTimeUnits = "s, ms, us, ns, gps_s or tai_s";

bool angleUnit(const std::string& u, double& k) {
  if (u == "rad")
    k = 1.0;
  else if (u == "mrad")
    k = 1e-3;
  else if (u == "urad")
    k = 1e-6;
  else if (u == "deg")
    k = kDegR;
  else if (u == "arcsec")
    k = kArcsecR;
  else
    return false;
  return true;
}
bool rateUnit(const std::string& u, double& k) {
  if (u == "rad/s")
    k = 1.0;
  else if (u == "deg/s")
    k = kDegR;
  else if (u == "deg/h")
    k = kDegR / 3600.0;
  else if (u == "arcsec/s")
    k = kArcsecR;
  else
    return false;
  return true;
}
bool velUnit(const std::string& u, double& k) {
  if (u == "m/s")
    k = 1.0;
  else if (u == "mm/s")
    k = 1e-3;
  else
    return false;
  return true;
}
bool accUnit(const std::string& u, double& k) {
  if (u == "m/s^2" || u == "m/s2")
    k = 1.0;
  else if (u == "g")
    k = kG0;
  else if (u == "mg")
    k = kG0 * 1e-3;
  else if (u == "ug")
    k = kG0 * 1e-6;
  else
    return false;
  return true;
}

/// The lines of a log, read as they are needed with bounded memory: a line longer than
/// kMaxLogLineBytes, a directory or a file that cannot be opened is an InputError naming the file
/// (and the line). A UTF-8 byte order mark at the start is skipped (editors write one). Comment
/// and blank lines are skipped by nextContent(); lines read ahead can be put back.
class LogLines {
 public:
  LogLines(const std::string& path, const char* what) : path_(path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw InputError(std::string(what) + " " + path + ": is a directory, expected a log file");
    f_ = std::fopen(path.c_str(), "rb");
    if (!f_) throw InputError(std::string(what) + " " + path + ": cannot open the file (" + std::strerror(errno) + ")");
    buf_.resize(1 << 16);
  }
  ~LogLines() {
    if (f_) std::fclose(f_);
  }
  LogLines(const LogLines&) = delete;
  LogLines& operator=(const LogLines&) = delete;

  /// The next line that is not a comment or blank; false at the end. no() is its number.
  bool nextContent(std::string& line) {
    if (!ahead_.empty()) {
      no_ = ahead_.front().first;
      line = std::move(ahead_.front().second);
      ahead_.pop_front();
      return true;
    }
    while (raw(line))
      if (!isComment(line)) return true;
    return false;
  }
  /// Delivers line (number no) again, after the others put back, before reading on.
  void putBack(std::size_t no, std::string line) { ahead_.emplace_back(no, std::move(line)); }
  std::size_t no() const { return no_; }
  std::uint64_t bytesRead() const { return bytes_; }  ///< of the file so far

 private:
  /// The next physical line, without its end of line.
  bool raw(std::string& line) {
    line.clear();
    for (;;) {
      if (pos_ == end_) {
        if (eof_) {
          if (line.empty() && !partial_) return false;
          partial_ = false;
          no_ = ++lines_;
          return true;
        }
        end_ = std::fread(buf_.data(), 1, buf_.size(), f_);
        bytes_ += end_;
        pos_ = 0;
        if (end_ == 0) {
          if (std::ferror(f_)) throw InputError(path_ + ":" + std::to_string(lines_ + 1) + ": read failed");
          eof_ = true;
          continue;
        }
        if (lines_ == 0 && !partial_ && line.empty() && end_ >= 3 && buf_[0] == '\xEF' && buf_[1] == '\xBB' &&
            buf_[2] == '\xBF')
          pos_ = 3;  // the UTF-8 byte order mark
      }
      const char* b = buf_.data() + pos_;
      const void* nl = std::memchr(b, '\n', end_ - pos_);
      const std::size_t take = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - b) : end_ - pos_;
      if (line.size() + take > kMaxLogLineBytes)
        throw InputError(path_ + ":" + std::to_string(lines_ + 1) + ": a line longer than " +
                         std::to_string(kMaxLogLineBytes) + " bytes: not a text log (or a binary or damaged file)");
      line.append(b, take);
      pos_ += take;
      partial_ = true;
      if (nl) {
        ++pos_;
        partial_ = false;
        no_ = ++lines_;
        return true;
      }
    }
  }

  std::string path_;
  std::FILE* f_ = nullptr;
  std::vector<char> buf_;
  std::size_t pos_ = 0, end_ = 0, lines_ = 0, no_ = 0;
  std::uint64_t bytes_ = 0;
  bool eof_ = false, partial_ = false;
  std::deque<std::pair<std::size_t, std::string>> ahead_;
};

int axisIndex(char c) { return c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1; }

}  // namespace

Mat3 parseAxisMap(const std::string& specIn, const std::string& what) {
  std::string spec;
  for (char c : specIn) spec += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  Mat3 C = Mat3::Zero();
  if (spec == "rfu" || spec == "identity") return Mat3::Identity();
  if (spec == "frd" || spec == "ned") spec = "y,x,-z";
  if (spec == "flu") spec = "-y,x,z";
  std::vector<Field> fs = split(spec);
  const std::string expected =
      "expected rfu, frd, ned, flu, a signed permutation such as \"y,x,-z\" (m axes from device axes) or 9 numbers (C "
      "row by row)";
  if (fs.size() == 3) {
    for (int r = 0; r < 3; ++r) {
      std::string t = fs[r].text;
      double sgn = 1.0;
      if (!t.empty() && (t[0] == '-' || t[0] == '+')) {
        sgn = t[0] == '-' ? -1.0 : 1.0;
        t = t.substr(1);
      }
      if (t.size() != 1 || axisIndex(t[0]) < 0) throw InputError(what + ": '" + fs[r].text + "': " + expected);
      C(r, axisIndex(t[0])) = sgn;
    }
  } else if (fs.size() == 9) {
    for (int k = 0; k < 9; ++k) {
      double v;
      if (!parseDouble(fs[k].text, v))
        throw InputError(what + ": element " + std::to_string(k + 1) + " '" + fs[k].text + "': " + expected);
      C(k / 3, k % 3) = v;
    }
  } else {
    throw InputError(what + ": '" + specIn + "': " + expected);
  }
  if ((C * C.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6)
    throw InputError(what + ": '" + specIn + "' is not a rotation (rows not orthonormal to 1e-6)");
  if (C.determinant() < 0)
    throw InputError(what + ": '" + specIn +
                     "' is a mirror (determinant -1): a right-handed device frame cannot map onto it");
  return C;
}

// ---------------------------------------------------------------------------------------------
// IMU

namespace {
/// A device clock that counts seconds of the GPS week (KF-GINS's time column) falls back by a
/// week at the rollover (Saturday/Sunday midnight GPS). A time more than half a week before the
/// previous one is taken as that: it and every later time go on a week later.
struct WeekUnwrap {
  static constexpr std::int64_t kWeekNs = 604800LL * 1'000'000'000LL;
  std::int64_t offset = 0;
  int rollovers = 0;
  void apply(bool deviceClock, bool first, std::int64_t prev, std::int64_t& t) {
    if (!deviceClock) return;
    t += offset;
    if (!first && t < prev - kWeekNs / 2) {
      offset += kWeekNs;
      t += kWeekNs;
      ++rollovers;
    }
  }
};

constexpr const char* kKfGinsLayout = "t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]";
constexpr const char* kPsinsLayout = "dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s] t[s]";

struct ImuColumns {
  int t = -1, status = -1;
  int inc[6] = {-1, -1, -1, -1, -1, -1};   // dtheta xyz, dv xyz
  int rate[6] = {-1, -1, -1, -1, -1, -1};  // gyro xyz, accel xyz
  double kInc[6] = {}, kRate[6] = {};
  std::int64_t tScale = 1;
  LogClock clock = LogClock::Device;
  bool rates = false;
  std::size_t n = 0;
};

ImuColumns imuColumns(const std::vector<Column>& cols, const std::string& file, std::size_t line) {
  ImuColumns c;
  c.n = cols.size();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const Column& k = cols[i];
    const int ii = static_cast<int>(i);
    auto axis = [&](const std::string& prefix) -> int {
      if (k.name.size() == prefix.size() + 1 && k.name.compare(0, prefix.size(), prefix) == 0)
        return axisIndex(k.name.back());
      return -1;
    };
    if (k.name == "t" || k.name == "time") {
      if (!timeUnit(k.unit, c.tScale, c.clock))
        fail(file, line, k.col, "expected the time unit " + std::string(kTimeUnits) + ", got '" + k.unit + "'");
      c.t = ii;
    } else if (int a = axis("dtheta_"); a >= 0) {
      if (!angleUnit(k.unit, c.kInc[a]))
        fail(file, line, k.col,
             "expected an angle unit (rad, mrad, urad, deg, arcsec) for " + k.name + ", got '" + k.unit + "'");
      c.inc[a] = ii;
    } else if (int b = axis("dv_"); b >= 0) {
      if (!velUnit(k.unit, c.kInc[3 + b]))
        fail(file, line, k.col, "expected a velocity unit (m/s, mm/s) for " + k.name + ", got '" + k.unit + "'");
      c.inc[3 + b] = ii;
    } else if (int g = axis("gyro_"); g >= 0) {
      if (!rateUnit(k.unit, c.kRate[g]))
        fail(file, line, k.col,
             "expected a rate unit (rad/s, deg/s, deg/h, arcsec/s) for " + k.name + ", got '" + k.unit + "'");
      c.rate[g] = ii;
    } else if (int f = axis("accel_"); f >= 0) {
      if (!accUnit(k.unit, c.kRate[3 + f]))
        fail(file, line, k.col,
             "expected a specific-force unit (m/s^2, g, mg, ug) for " + k.name + ", got '" + k.unit + "'");
      c.rate[3 + f] = ii;
    } else if (k.name == "status") {
      c.status = ii;
    } else if (k.name != "skip") {
      fail(
          file, line, k.col,
          "expected a column t, dtheta_x|y|z, dv_x|y|z, gyro_x|y|z, accel_x|y|z, status or skip, got '" + k.name + "'");
    }
  }
  if (c.t < 0) fail(file, line, 1, "expected a time column t[unit] in the header");
  const bool anyInc = std::any_of(std::begin(c.inc), std::end(c.inc), [](int v) { return v >= 0; });
  const bool anyRate = std::any_of(std::begin(c.rate), std::end(c.rate), [](int v) { return v >= 0; });
  if (anyInc && anyRate)
    fail(file, line, 1, "expected either increments (dtheta_*, dv_*) or rates (gyro_*, accel_*), not both");
  if (!anyInc && !anyRate)
    fail(file, line, 1, "expected increments dtheta_x|y|z and dv_x|y|z, or rates gyro_x|y|z and accel_x|y|z");
  c.rates = anyRate;
  static const char* names[2][6] = {{"dtheta_x", "dtheta_y", "dtheta_z", "dv_x", "dv_y", "dv_z"},
                                    {"gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"}};
  for (int a = 0; a < 6; ++a)
    if ((c.rates ? c.rate[a] : c.inc[a]) < 0)
      fail(file, line, 1, std::string("expected a column ") + names[c.rates][a] + " in the header");
  return c;
}

/// Which column of a headerless 7-column file is the time: the one that increases by a steady step.
int steadyTimeColumn(const std::vector<std::vector<double>>& rows, int col) {
  if (rows.size() < 3) return 0;
  std::vector<double> d;
  for (std::size_t i = 1; i < rows.size(); ++i) d.push_back(rows[i][col] - rows[i - 1][col]);
  const double med = [&] {
    std::vector<double> s = d;
    std::nth_element(s.begin(), s.begin() + static_cast<long>(s.size() / 2), s.end());
    return s[s.size() / 2];
  }();
  if (!(med > 0)) return 0;
  for (double x : d)
    if (!(x > 0.5 * med && x < 1.5 * med)) return 0;
  return 1;
}
}  // namespace

struct ImuLogStream::Impl {
  explicit Impl(const std::string& p) : path(p), in(p, "IMU log") {}
  std::string path;
  LogLines in;
  ImuLog log;  // without samples
  ImuColumns c;
  std::string layout;
  WeekUnwrap week;
  bool requireIncreasing = true;
  bool haveLast = false;
  std::int64_t lastT = 0;
  std::string line;
};

ImuLogStream::ImuLogStream(const std::string& path, const ImuLogOptions& opt, bool requireIncreasingTimes)
    : d_(std::make_unique<Impl>(path)) {
  d_->requireIncreasing = requireIncreasingTimes;
  LogLines& in = d_->in;
  ImuLog& log = d_->log;
  log.file = path;
  std::string line;
  if (!in.nextContent(line)) throw InputError(path + ": the IMU log has no data");
  std::size_t no = in.no();
  std::vector<Field> first = split(line);
  const bool header = !first.empty() && !isNumber(first[0].text);
  auto numericLine = [](const std::string& l) {
    const std::vector<Field> f = split(l);
    return f.empty() || isNumber(f[0].text);
  };
  std::string layout;
  std::size_t headerLine = no;
  Mat3 layoutAxes = Mat3::Identity();
  std::string format = opt.format;
  if (!opt.columns.empty()) {
    layout = opt.columns;
    format = "columns";
    // The file's own header lines (not StarCal's) are skipped.
    bool more = true;
    while (more && !numericLine(line)) more = in.nextContent(line);
    if (more) in.putBack(in.no(), line);
    headerLine = 0;
  } else if (format == "kf-gins" || format == "psins") {
    layout = format == "kf-gins" ? kKfGinsLayout : kPsinsLayout;
    if (format == "kf-gins") layoutAxes = parseAxisMap("frd", "kf-gins");
    if (!header) in.putBack(no, line);
    headerLine = 0;
  } else if (format == "starcal" || (format == "auto" && header)) {
    if (!header) fail(path, no, 1, "expected a header line of name[unit] columns, e.g. " + std::string(kKfGinsLayout));
    layout = line;
    format = "starcal";
  } else if (format == "auto") {
    // Headerless: KF-GINS (time first) or PSINS [wm vm t] (time last), told apart on the first 50 lines.
    std::vector<std::vector<double>> rows;
    std::vector<std::pair<std::size_t, std::string>> seen;
    bool more = true;
    while (more && rows.size() < 50) {
      const std::vector<Field> fs = split(line);
      if (fs.size() != 7)
        fail(path, in.no(), 1,
             "expected a header line, or the 7 columns of a KF-GINS or PSINS file, got " + std::to_string(fs.size()) +
                 " fields");
      std::vector<double> r(7);
      for (int c = 0; c < 7; ++c)
        if (!parseDouble(fs[c].text, r[c]))
          fail(path, in.no(), fs[c].col, "expected a number, got '" + fs[c].text + "'");
      rows.push_back(r);
      seen.emplace_back(in.no(), line);
      if (rows.size() < 50) more = in.nextContent(line);
    }
    for (auto& [n, l] : seen) in.putBack(n, std::move(l));
    const int t0 = steadyTimeColumn(rows, 0), t6 = steadyTimeColumn(rows, 6);
    if (t0 == t6)
      fail(path, no, 1,
           "cannot tell a KF-GINS file (time first) from a PSINS file (time last): give --imu-format or --imu-columns");
    format = t0 ? "kf-gins" : "psins";
    layout = t0 ? kKfGinsLayout : kPsinsLayout;
    if (t0) layoutAxes = parseAxisMap("frd", "kf-gins");
    headerLine = 0;
  } else {
    throw InputError("IMU format '" + format + "': expected auto, starcal, kf-gins or psins");
  }
  const std::string where = headerLine ? path : std::string(format == "columns" ? "--imu-columns" : format.c_str());
  const ImuColumns c =
      imuColumns(parseHeader(split(layout), where, headerLine ? headerLine : 1), where, headerLine ? headerLine : 1);
  log.layout = layout;
  log.format = format;
  log.clock = c.clock;
  log.rates = c.rates;
  log.axes = opt.axes ? *opt.axes : layoutAxes;
  d_->c = c;
  d_->layout = layout;
}

ImuLogStream::~ImuLogStream() = default;

bool ImuLogStream::next(Sample& s) {
  Impl& d = *d_;
  const ImuColumns& c = d.c;
  const std::string& path = d.path;
  if (!d.in.nextContent(d.line)) return false;
  const std::size_t no = d.in.no();
  const std::vector<Field> fs = split(d.line);
  if (fs.size() != c.n)
    fail(path, no, fs.empty() ? 1 : fs.back().col,
         "expected " + std::to_string(c.n) + " fields (" + d.layout + "), got " + std::to_string(fs.size()));
  s = Sample{};
  s.line = no;
  if (const TimeParse tp = parseTimeNs(fs[c.t].text, c.tScale, s.t_ns); tp != TimeParse::Ok)
    fail(path, no, fs[c.t].col, timeError(tp, "the time t", fs[c.t].text));
  d.week.apply(d.log.clock == LogClock::Device, !d.haveLast, d.haveLast ? d.lastT : 0, s.t_ns);
  d.log.weekRollovers = d.week.rollovers;
  if (d.requireIncreasing && d.haveLast && s.t_ns <= d.lastT)
    fail(path, no, fs[c.t].col, "expected a time after the previous sample's, got '" + fs[c.t].text + "'");
  double v[6];
  for (int a = 0; a < 6; ++a) {
    const int col = c.rates ? c.rate[a] : c.inc[a];
    if (!parseDouble(fs[col].text, v[a]))
      fail(path, no, fs[col].col,
           "expected a number (column " + std::to_string(col + 1) + "), got '" + fs[col].text + "'");
    v[a] *= c.rates ? c.kRate[a] : c.kInc[a];
    // No sensor reads 1e6 rad/s or 1e6 m/s^2 (100 000 g); beyond, the unit scaling could reach inf.
    if (!(std::abs(v[a]) <= kMaxImuLogValue))
      fail(path, no, fs[col].col,
           "expected a sensor value (at most 1e6 in SI units: rad, m/s, rad/s, m/s^2), got '" + fs[col].text +
               "' in the column's unit");
  }
  if (c.status >= 0) {
    double st;
    if (!parseDouble(fs[c.status].text, st) || st < 0 || st != std::floor(st) || st > 4294967295.0)
      fail(path, no, fs[c.status].col, "expected the status as an unsigned integer, got '" + fs[c.status].text + "'");
    s.status = static_cast<std::uint32_t>(st);
  }
  s.a = d.log.axes * Vec3(v[0], v[1], v[2]);
  s.b = d.log.axes * Vec3(v[3], v[4], v[5]);
  d.lastT = s.t_ns;
  d.haveLast = true;
  return true;
}

const ImuLog& ImuLogStream::info() const { return d_->log; }

std::uint64_t ImuLogStream::bytesRead() const { return d_->in.bytesRead(); }

std::uint64_t ImuLogStream::fileSize() const {
  std::error_code ec;
  const auto n = std::filesystem::file_size(d_->path, ec);
  return ec ? 0 : static_cast<std::uint64_t>(n);
}

std::uint64_t ImuLogStream::maxSamples() const {
  std::FILE* f = std::fopen(d_->path.c_str(), "rb");
  if (!f) return 0;
  std::vector<char> buf(1 << 20);
  std::uint64_t lines = 1;
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), f)) > 0;)
    lines += static_cast<std::uint64_t>(std::count(buf.data(), buf.data() + n, '\n'));
  std::fclose(f);
  return lines;
}

const std::string& ImuLogStream::lineText() const { return d_->line; }

std::string ImuLogStream::withValues(const std::string& line, const Vec3& a, const Vec3& b) const {
  const ImuColumns& c = d_->c;
  const std::vector<Field> fs = split(line);
  if (fs.size() != c.n)
    throw InputError(d_->path + ": expected a sample line of " + std::to_string(c.n) + " fields, got '" + line + "'");
  const Vec3 va = d_->log.axes.transpose() * a, vb = d_->log.axes.transpose() * b;  // the axis map is a rotation
  const double v[6] = {va.x(), va.y(), va.z(), vb.x(), vb.y(), vb.z()};
  std::vector<std::pair<int, std::string>> put;  // field index, new text
  for (int k = 0; k < 6; ++k) {
    const int col = c.rates ? c.rate[k] : c.inc[k];
    const double unit = c.rates ? c.kRate[k] : c.kInc[k];
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v[k] / unit);
    put.emplace_back(col, std::string(buf, r.ptr));
  }
  // From the last field to the first: the positions of the ones before stay valid.
  std::sort(put.begin(), put.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::string out = line;
  for (const auto& [col, text] : put) {
    const Field& f = fs[static_cast<std::size_t>(col)];
    out.replace(static_cast<std::size_t>(f.col - 1), f.text.size(), text);
  }
  return out;
}

ImuLog readImuLog(const std::string& path, const ImuLogOptions& opt) {
  ImuLogStream st(path, opt, true);
  ImuLog log = st.info();
  std::vector<Vec3> rateW, rateF;  // rates (when rates), before integration
  ImuLogStream::Sample x;
  while (true) {
    if (!st.next(x)) break;
    checkLimit(log.samples.size(), kMaxImuLogSamples, path, x.line, "IMU samples");
    ImuLog::Sample s;
    s.t_ns = x.t_ns;
    s.status = x.status;
    if (log.rates) {
      rateW.push_back(x.a);
      rateF.push_back(x.b);
    } else {
      s.dtheta = x.a;
      s.dvel = x.b;
    }
    log.samples.push_back(s);
  }
  log.weekRollovers = st.info().weekRollovers;
  if (log.samples.size() < 2) throw InputError(path + ": the IMU log has fewer than 2 samples");
  {
    // Times within +-kMaxAbsTimeNs: every difference fits.
    std::vector<std::int64_t> d;
    d.reserve(log.samples.size() - 1);
    for (std::size_t k = 1; k < log.samples.size(); ++k) d.push_back(log.samples[k].t_ns - log.samples[k - 1].t_ns);
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    log.periodNs = d[d.size() / 2];
  }
  if (log.rates) {
    // Rates are instantaneous: the increment over (t_{k-1}, t_k] by the trapezoid rule; the
    // first sample over one median period at its own rate.
    for (std::size_t k = 0; k < log.samples.size(); ++k) {
      if (k == 0) {
        const double dt = static_cast<double>(log.periodNs) * 1e-9;
        log.samples[k].dtheta = rateW[k] * dt;
        log.samples[k].dvel = rateF[k] * dt;
      } else {
        const double dt = static_cast<double>(log.samples[k].t_ns - log.samples[k - 1].t_ns) * 1e-9;
        log.samples[k].dtheta = 0.5 * (rateW[k] + rateW[k - 1]) * dt;
        log.samples[k].dvel = 0.5 * (rateF[k] + rateF[k - 1]) * dt;
      }
    }
  }
  return log;
}

// ---------------------------------------------------------------------------------------------
// Star frames

namespace {
constexpr const char* kCov[6] = {"c_xx", "c_xy", "c_xz", "c_yy", "c_yz", "c_zz"};
constexpr const char* kSig[3] = {"sigma_x", "sigma_y", "sigma_z"};

/// Where an attitude table's columns are (-1: absent) and their units.
struct AttitudeColumns {
  int t = -1, q[4] = {-1, -1, -1, -1}, cov[6] = {-1, -1, -1, -1, -1, -1}, sigma[3] = {-1, -1, -1}, frame = -1,
      stars = -1;
  std::int64_t tScale = 1;
  double covUnit[6] = {1, 1, 1, 1, 1, 1}, sigmaUnit[3] = {1, 1, 1};  ///< to rad^2 and rad
  bool anyCov = false;                                               ///< the covariance, else the sigmas
};

/// The covariance units: rad^2 per unit; false for another.
bool covarianceUnit(const std::string& u, double& k) {
  if (u == "rad2" || u == "rad^2")
    k = 1.0;
  else if (u == "arcsec2" || u == "arcsec^2")
    k = kArcsecR * kArcsecR;
  else if (u == "urad2" || u == "urad^2")
    k = 1e-12;
  else
    return false;
  return true;
}

/// Column k of the header into c, with its unit; false when its name is not an attitude column's.
bool attitudeColumn(const Column& col, int k, AttitudeColumns& c, const std::string& where, std::size_t hl,
                    LogClock& clock) {
  if (col.name == "t" || col.name == "time") {
    if (!timeUnit(col.unit, c.tScale, clock))
      fail(where, hl, col.col, "expected the time unit " + std::string(kTimeUnits) + ", got '" + col.unit + "'");
    c.t = k;
    return true;
  }
  for (int a = 0; a < 4; ++a)
    if (col.name == std::string("q_") + "wxyz"[a]) {
      if (!col.unit.empty() && col.unit != "1")
        fail(where, hl, col.col, "expected a quaternion component without a unit, got '[" + col.unit + "]'");
      c.q[a] = k;
      return true;
    }
  for (int a = 0; a < 6; ++a)
    if (col.name == kCov[a]) {
      if (!covarianceUnit(col.unit, c.covUnit[a]))
        fail(where, hl, col.col,
             std::string("expected the covariance unit rad2, urad2 or arcsec2 for ") + kCov[a] + ", got '" + col.unit +
                 "'");
      c.cov[a] = k;
      return true;
    }
  for (int a = 0; a < 3; ++a)
    if (col.name == kSig[a]) {
      if (!angleUnit(col.unit, c.sigmaUnit[a]))
        fail(where, hl, col.col,
             std::string("expected an angle unit for ") + kSig[a] + " (rad, mrad, urad, deg, arcsec), got '" +
                 col.unit + "'");
      c.sigma[a] = k;
      return true;
    }
  if (col.name == "frame") {
    c.frame = k;
    return true;
  }
  if (col.name == "stars") {
    c.stars = k;
    return true;
  }
  return col.name == "skip";
}

/// The columns of an attitude header (at line hl of where): every column known, the time, the
/// quaternion and either the covariance or the sigmas complete. The time unit sets clock.
AttitudeColumns attitudeColumns(const std::vector<Column>& cols, const std::string& where, std::size_t hl,
                                LogClock& clock) {
  AttitudeColumns c;
  for (std::size_t k = 0; k < cols.size(); ++k)
    if (!attitudeColumn(cols[k], static_cast<int>(k), c, where, hl, clock))
      fail(
          where, hl, cols[k].col,
          "expected an attitude column t, q_w, q_x, q_y, q_z, c_xx ... c_zz, sigma_x|y|z, frame, stars or skip, got '" +
              cols[k].name + "'");
  if (c.t < 0) fail(where, hl, 1, "expected a time column t[unit]");
  for (int a = 0; a < 4; ++a)
    if (c.q[a] < 0)
      fail(where, hl, 1, std::string("expected the quaternion column q_") + "wxyz"[a] + " (C_c_s, scalar first)");
  c.anyCov = std::any_of(std::begin(c.cov), std::end(c.cov), [](int v) { return v >= 0; });
  const bool anySig = std::any_of(std::begin(c.sigma), std::end(c.sigma), [](int v) { return v >= 0; });
  if (c.anyCov && anySig)
    fail(where, hl, 1, "expected either the covariance c_xx ... c_zz or the sigmas sigma_x|y|z, got both");
  if (!c.anyCov && !anySig)
    fail(where, hl, 1,
         "expected the attitude's covariance (c_xx c_xy c_xz c_yy c_yz c_zz) or its sigmas (sigma_x sigma_y sigma_z)");
  for (int a = 0; a < 6 && c.anyCov; ++a)
    if (c.cov[a] < 0) fail(where, hl, 1, std::string("expected the covariance column ") + kCov[a]);
  for (int a = 0; a < 3 && anySig; ++a)
    if (c.sigma[a] < 0) fail(where, hl, 1, std::string("expected the sigma column ") + kSig[a]);
  return c;
}

/// The record's quaternion C_c_dev: a unit quaternion to 1e-6, normalised.
Quat attitudeQuaternion(const std::vector<Field>& fs, const AttitudeColumns& c, const std::string& path,
                        std::size_t no) {
  double q[4];
  for (int k = 0; k < 4; ++k)
    if (!parseDouble(fs[c.q[k]].text, q[k]))
      fail(path, no, fs[c.q[k]].col,
           std::string("expected q_") + "wxyz"[k] + " (a number), got '" + fs[c.q[k]].text + "'");
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(std::abs(qn - 1.0) <= 1e-6))
    fail(path, no, fs[c.q[0]].col, "expected a unit quaternion (|q| = 1 to 1e-6), got |q| = " + std::to_string(qn));
  return Quat(q[0] / qn, q[1] / qn, q[2] / qn, q[3] / qn);
}

/// The record's attitude covariance in the device frame, rad^2: from the six elements or the
/// three sigmas, positive definite and every axis in range.
Mat3 attitudeCovariance(const std::vector<Field>& fs, const AttitudeColumns& c, const std::string& path,
                        std::size_t no) {
  Mat3 cov = Mat3::Zero();
  if (c.anyCov) {
    const int ij[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    for (int k = 0; k < 6; ++k) {
      double v;
      if (!parseDouble(fs[c.cov[k]].text, v))
        fail(path, no, fs[c.cov[k]].col,
             std::string("expected ") + kCov[k] + " (a number), got '" + fs[c.cov[k]].text + "'");
      cov(ij[k][0], ij[k][1]) = cov(ij[k][1], ij[k][0]) = v * c.covUnit[k];
    }
  } else {
    for (int k = 0; k < 3; ++k) {
      double v;
      if (!parseDouble(fs[c.sigma[k]].text, v) || !(v > 0))
        fail(path, no, fs[c.sigma[k]].col,
             std::string("expected ") + kSig[k] + " > 0, got '" + fs[c.sigma[k]].text + "'");
      cov(k, k) = v * c.sigmaUnit[k] * v * c.sigmaUnit[k];
    }
  }
  const int at = fs[c.anyCov ? c.cov[0] : c.sigma[0]].col;
  const Eigen::LLT<Mat3> llt(cov);
  if (llt.info() != Eigen::Success || !(cov.diagonal().minCoeff() > 0))
    fail(path, no, at, "expected a positive-definite covariance of the attitude error");
  if (!attitudeCovarianceInRange(cov))
    fail(path, no, at,
         "expected every axis of the attitude covariance between 1e-8 and 0.1 rad (1-sigma; is the unit right?)");
  return cov;
}

/// The reference frame of a record: gcrs (1) or simple-inertial (0).
std::uint8_t attitudeFrame(const Field& f, const std::string& path, std::size_t no) {
  std::string name = f.text;
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (name == "gcrs" || name == "icrs" || name == "1") return lk::attitude_frame::kGcrs;
  if (name == "simple-inertial" || name == "0") return lk::attitude_frame::kSimpleInertial;
  fail(path, no, f.col, "expected the frame gcrs (1) or simple-inertial (0), got '" + f.text + "'");
}

/// The number of stars a record's solution used (0 to 65535).
std::uint16_t attitudeStars(const Field& f, const std::string& path, std::size_t no) {
  double v;
  if (!parseDouble(f.text, v) || v < 0 || v > 65535 || v != std::floor(v))
    fail(path, no, f.col, "expected the number of stars used (0 to 65535), got '" + f.text + "'");
  return static_cast<std::uint16_t>(v);
}

/// The attitude table of a tracker that outputs attitude (docs/formats.md, "Attitude records").
/// in is at the first line after the header; cols the parsed header.
void readAttitudeTable(const std::string& path, LogLines& in, const std::vector<Column>& cols, const std::string& where,
                       std::size_t hl, StarLog& log) {
  const AttitudeColumns c = attitudeColumns(cols, where, hl, log.clock);
  const Quat qAxes(log.axes.transpose());  // C_dev_s (v_s = axes v_dev)
  WeekUnwrap week;
  std::string line;
  while (in.nextContent(line)) {
    const std::size_t no = in.no();
    const std::vector<Field> fs = split(line);
    checkLimit(log.attitudes.size(), kMaxStarLogLines, path, no, "attitude records");
    if (fs.size() != cols.size())
      fail(
          path, no, fs.empty() ? 1 : fs.back().col,
          "expected " + std::to_string(cols.size()) + " fields (" + log.layout + "), got " + std::to_string(fs.size()));
    LogAttitude a;
    a.line = no;
    const Field& ft = fs[c.t];
    if (const TimeParse tp = parseTimeNs(ft.text, c.tScale, a.t_ns); tp != TimeParse::Ok)
      fail(path, no, ft.col, timeError(tp, "the time t", ft.text));
    week.apply(log.clock == LogClock::Device, log.attitudes.empty(),
               log.attitudes.empty() ? 0 : log.attitudes.back().t_ns, a.t_ns);
    if (!log.attitudes.empty() && a.t_ns <= log.attitudes.back().t_ns)
      fail(path, no, ft.col,
           "expected a time after the previous record's (one attitude per time, in time order), got '" + ft.text + "'");
    const Quat qdev = attitudeQuaternion(fs, c, path, no);  // C_c_dev
    a.q_c_s = (qdev * qAxes).normalized();                  // C_c_s = C_c_dev C_dev_s
    a.cov = log.axes * attitudeCovariance(fs, c, path, no) * log.axes.transpose();
    if (c.frame >= 0) a.frame = attitudeFrame(fs[c.frame], path, no);
    if (c.stars >= 0) a.stars = attitudeStars(fs[c.stars], path, no);
    log.attitudes.push_back(a);
  }
  log.weekRollovers = week.rollovers;
  if (log.attitudes.empty()) throw InputError(path + ": the attitude log has no records");
}
}  // namespace

namespace {
/// The header of a star log: its text, and where it was given (for messages).
struct StarLayout {
  std::string text;
  std::string where;
  std::size_t line = 1;
};

/// The layout of a star log whose first content line is `line`: the file's header, or
/// --star-columns (then the file's own header lines, not StarCal's, are skipped and the first
/// data line is put back).
StarLayout starLayout(LogLines& in, std::string& line, const StarLogOptions& opt, const std::string& path) {
  StarLayout lay{opt.columns, "--star-columns", 1};
  if (lay.text.empty()) {
    const std::vector<Field> fs = split(line);
    if (fs.empty() || isNumber(fs[0].text))
      fail(path, in.no(), 1,
           "expected a header line, e.g. t[s] code id u_x u_y u_z sigma[arcsec] mag (or give --star-columns)");
    lay.text = line;
    lay.line = in.no();
    lay.where = path;
  } else {
    bool more = true;
    while (more && !split(line).empty() && !isNumber(split(line)[0].text)) more = in.nextContent(line);
    if (more) in.putBack(in.no(), line);
  }
  return lay;
}

/// A header with a quaternion column is an attitude table.
bool isAttitudeHeader(const std::vector<Column>& cols) {
  return std::any_of(cols.begin(), cols.end(), [](const Column& col) {
    return col.name == "q_w" || col.name == "q_x" || col.name == "q_y" || col.name == "q_z";
  });
}

/// Where a star table's columns are (-1: absent) and their units.
struct StarColumns {
  int t = -1, code = -1, id = -1, u[3] = {-1, -1, -1}, sigma = -1, mag = -1;
  std::int64_t tScale = 1;
  double kSigma = 1.0;  ///< rad per unit of sigma
};

/// The columns of a star header (at line hl of where): every column known, the time and the
/// direction complete, no id without a code. The time unit sets clock.
StarColumns starColumns(const std::vector<Column>& cols, const std::string& where, std::size_t hl, LogClock& clock) {
  StarColumns c;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const Column& col = cols[k];
    const int kk = static_cast<int>(k);
    if (col.name == "t" || col.name == "time") {
      if (!timeUnit(col.unit, c.tScale, clock))
        fail(where, hl, col.col, "expected the time unit " + std::string(kTimeUnits) + ", got '" + col.unit + "'");
      c.t = kk;
    } else if (col.name == "code" || col.name == "catalogue" || col.name == "catalog") {
      c.code = kk;
    } else if (col.name == "id") {
      c.id = kk;
    } else if (col.name.size() == 3 && col.name.compare(0, 2, "u_") == 0 && axisIndex(col.name[2]) >= 0) {
      c.u[axisIndex(col.name[2])] = kk;
    } else if (col.name == "sigma") {
      if (!angleUnit(col.unit, c.kSigma))
        fail(where, hl, col.col,
             "expected an angle unit for sigma (rad, mrad, urad, deg, arcsec), got '" + col.unit + "'");
      c.sigma = kk;
    } else if (col.name == "mag" || col.name == "magnitude") {
      c.mag = kk;
    } else if (col.name != "skip") {
      fail(where, hl, col.col,
           "expected a column t, code, id, u_x, u_y, u_z, sigma, mag or skip, got '" + col.name + "'");
    }
  }
  if (c.t < 0) fail(where, hl, 1, "expected a time column t[unit]");
  for (int a = 0; a < 3; ++a)
    if (c.u[a] < 0)
      fail(where, hl, 1,
           std::string("expected a column u_") + "xyz"[a] + " (the unit vector in the star-sensor frame)");
  if (c.id >= 0 && c.code < 0)
    fail(where, hl, cols[c.id].col, "expected a code column with the id column (0 none, 1 HIP, 2 HR, 3 TYC, 255 row)");
  return c;
}

/// The protocol's catalogue code of a star line: a name (none, hip, hr, tyc, row) or its number.
std::uint8_t catalogueCode(const Field& f, const std::string& path, std::size_t no) {
  std::string code = f.text;
  std::transform(code.begin(), code.end(), code.begin(), [](unsigned char ch) { return std::tolower(ch); });
  double v;
  if (code == "none" || code == "-") return 0;
  if (code == "hip") return 1;
  if (code == "hr") return 2;
  if (code == "tyc") return 3;
  if (code == "row") return 255;
  if (parseDouble(code, v) && (v == 0 || v == 1 || v == 2 || v == 3 || v == 255)) return static_cast<std::uint8_t>(v);
  fail(path, no, f.col,
       "expected the catalogue code 0 (none), 1 (HIP), 2 (HR), 3 (TYC) or 255 (row), got '" + f.text + "'");
}

/// The catalogue number of a star line: TYC1-TYC2-TYC3 for Tycho-2 (code 3), else an unsigned integer.
std::uint32_t catalogueId(const Field& f, std::uint8_t code, const std::string& path, std::size_t no) {
  const std::string& id = f.text;
  const auto d1 = id.find('-');
  double v;
  if (code == 3 && d1 != std::string::npos && d1 > 0) {
    const auto d2 = id.find('-', d1 + 1);
    double a, b, cnum;
    if (d2 == std::string::npos || !parseDouble(id.substr(0, d1), a) ||
        !parseDouble(id.substr(d1 + 1, d2 - d1 - 1), b) || !parseDouble(id.substr(d2 + 1), cnum) || a < 0 || a > 9999 ||
        b < 0 || b > 99999 || cnum < 0 || cnum > 9)
      fail(path, no, f.col, "expected a Tycho-2 id TYC1-TYC2-TYC3, got '" + id + "'");
    return static_cast<std::uint32_t>(a * 100000 + b * 10 + cnum);
  }
  if (parseDouble(id, v) && v >= 0 && v <= 4294967295.0 && v == std::floor(v)) return static_cast<std::uint32_t>(v);
  fail(path, no, f.col, "expected the catalogue id (an unsigned integer), got '" + id + "'");
}

/// One star (or spot) of a star line: code, id, direction in s (axes: C_s_dev), sigma, magnitude.
LogStar starOfLine(const std::vector<Field>& fs, const StarColumns& c, const Mat3& axes, const std::string& path,
                   std::size_t no) {
  LogStar s;
  if (c.code >= 0) s.code = catalogueCode(fs[c.code], path, no);
  if (c.id >= 0 && s.code != 0) s.id = catalogueId(fs[c.id], s.code, path, no);
  Vec3 u;
  for (int a = 0; a < 3; ++a)
    if (!parseDouble(fs[c.u[a]].text, u[a]))
      fail(path, no, fs[c.u[a]].col,
           std::string("expected u_") + "xyz"[a] + " (a number), got '" + fs[c.u[a]].text + "'");
  const double n = u.norm();
  if (!(std::abs(n - 1.0) < 1e-3))
    fail(path, no, fs[c.u[0]].col,
         "expected a unit vector u_x u_y u_z (|u| = 1 to 1e-3), got |u| = " + std::to_string(n));
  s.u_s = axes * (u / n);
  if (c.sigma >= 0) {
    const Field& f = fs[c.sigma];
    double v;
    if (!parseDouble(f.text, v) || v < 0) fail(path, no, f.col, "expected sigma >= 0, got '" + f.text + "'");
    s.sigma = v * c.kSigma;
    if (s.sigma != 0 && !(s.sigma >= kMinMeasurementSigma && s.sigma <= kMaxMeasurementSigma))
      fail(path, no, f.col,
           "expected sigma 0 (unknown) or between 1e-8 and 0.1 rad (2 mas to 5.7 deg), got '" + f.text +
               "' in the column's unit");
  }
  s.magnitude = std::numeric_limits<double>::quiet_NaN();
  if (c.mag >= 0 && fs[c.mag].text != "-") {
    double v;
    if (!parseDouble(fs[c.mag].text, v))
      fail(path, no, fs[c.mag].col, "expected the magnitude (a number or -), got '" + fs[c.mag].text + "'");
    s.magnitude = v;
  }
  return s;
}

/// The star lines after the header: lines with the same time form one frame, a line with u_x
/// '-' a frame with no star.
void readStarTable(const std::string& path, LogLines& in, const StarColumns& c, std::size_t columns, StarLog& log) {
  WeekUnwrap week;
  std::size_t starLines = 0;
  std::string line;
  while (in.nextContent(line)) {
    const std::size_t no = in.no();
    const std::vector<Field> fs = split(line);
    checkLimit(starLines++, kMaxStarLogLines, path, no, "star lines");
    if (fs.size() != columns)
      fail(path, no, fs.empty() ? 1 : fs.back().col,
           "expected " + std::to_string(columns) + " fields (" + log.layout + "), got " + std::to_string(fs.size()));
    const Field& ft = fs[c.t];
    std::int64_t t = 0;
    if (const TimeParse tp = parseTimeNs(ft.text, c.tScale, t); tp != TimeParse::Ok)
      fail(path, no, ft.col, timeError(tp, "the time t", ft.text));
    week.apply(log.clock == LogClock::Device, log.frames.empty(), log.frames.empty() ? 0 : log.frames.back().t_ns, t);
    if (!log.frames.empty() && t < log.frames.back().t_ns)
      fail(path, no, ft.col,
           "expected a time at or after the previous line's (frames in time order), got '" + ft.text + "'");
    if (log.frames.empty() || log.frames.back().t_ns != t) log.frames.push_back({t, {}, no});
    if (fs[c.u[0]].text == "-") continue;  // a frame with no star
    if (log.frames.back().stars.size() >= kMaxStarsPerLogFrame)
      fail(path, no, ft.col,
           "more than " + std::to_string(kMaxStarsPerLogFrame) + " stars in the frame at t = '" + ft.text +
               "' (from line " + std::to_string(log.frames.back().line) +
               "): one star frame carries at most that many (docs/protocol.md)");
    const LogStar s = starOfLine(fs, c, log.axes, path, no);
    if (s.code == 0)
      ++log.spots;
    else
      ++log.stars;
    log.frames.back().stars.push_back(s);
  }
  log.weekRollovers = week.rollovers;
  if (log.frames.empty()) throw InputError(path + ": the star log has no frames");
}
}  // namespace

StarLog readStarLog(const std::string& path, const StarLogOptions& opt) {
  LogLines in(path, "star log");
  StarLog log;
  log.file = path;
  log.axes = opt.axes ? *opt.axes : Mat3::Identity();
  std::string line;
  if (!in.nextContent(line)) throw InputError(path + ": the star log has no data");
  const StarLayout lay = starLayout(in, line, opt, path);
  log.layout = lay.text;
  const std::vector<Column> cols = parseHeader(split(log.layout), lay.where, lay.line);
  if (isAttitudeHeader(cols)) {
    readAttitudeTable(path, in, cols, lay.where, lay.line, log);
    return log;
  }
  const StarColumns c = starColumns(cols, lay.where, lay.line, log.clock);
  readStarTable(path, in, c, cols.size(), log);
  return log;
}

// ---------------------------------------------------------------------------------------------
// Clock pairs

ClockLog readClockLog(const std::string& path) {
  LogLines in(path, "clock log");
  ClockLog log;
  log.file = path;
  std::string line;
  if (!in.nextContent(line)) throw InputError(path + ": the clock log has no data");
  const std::vector<Field> hf = split(line);
  if (hf.empty() || isNumber(hf[0].text))
    fail(path, in.no(), 1, "expected a header line, e.g. device[s] tai[s] accuracy[ns]");
  log.layout = line;
  const std::size_t hl = in.no();
  const std::vector<Column> cols = parseHeader(hf, path, hl);
  int cd = -1, cref = -1, ca = -1, cc = -1;
  std::string ref;
  std::int64_t dScale = 1, aScale = 1;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const Column& c = cols[k];
    const int kk = static_cast<int>(k);
    LogClock clk;
    if (c.name == "device") {
      if (!timeUnit(c.unit, dScale, clk) || clk != LogClock::Device)
        fail(path, hl, c.col, "expected the device time unit s, ms, us or ns, got '" + c.unit + "'");
      cd = kk;
    } else if (c.name == "tai" || c.name == "gps" || c.name == "utc") {
      if (cref >= 0) fail(path, hl, c.col, "expected one reference column (tai, gps or utc), got a second");
      if ((c.name == "utc") != (c.unit == "iso") || (c.name != "utc" && c.unit != "s"))
        fail(path, hl, c.col, "expected tai[s], gps[s] or utc[iso], got '" + c.name + "[" + c.unit + "]'");
      cref = kk;
      ref = c.name;
    } else if (c.name == "accuracy") {
      if (!timeUnit(c.unit, aScale, clk) || clk != LogClock::Device)
        fail(path, hl, c.col, "expected the accuracy unit s, ms, us or ns, got '" + c.unit + "'");
      ca = kk;
    } else if (c.name == "clock") {
      cc = kk;
    } else if (c.name != "skip") {
      fail(path, hl, c.col, "expected a column device, tai, gps, utc, accuracy, clock or skip, got '" + c.name + "'");
    }
  }
  if (cd < 0) fail(path, hl, 1, "expected a column device[unit]");
  if (cref < 0) fail(path, hl, 1, "expected a reference column tai[s], gps[s] or utc[iso]");
  WeekUnwrap week;
  while (in.nextContent(line)) {
    const std::size_t no = in.no();
    const std::vector<Field> fs = split(line);
    checkLimit(log.pairs.size(), kMaxClockLogPairs, path, no, "clock pairs");
    if (fs.size() != cols.size())
      fail(
          path, no, fs.empty() ? 1 : fs.back().col,
          "expected " + std::to_string(cols.size()) + " fields (" + log.layout + "), got " + std::to_string(fs.size()));
    ClockPair p;
    if (const TimeParse tp = parseTimeNs(fs[cd].text, dScale, p.device_ns); tp != TimeParse::Ok)
      fail(path, no, fs[cd].col, timeError(tp, "the device time", fs[cd].text));
    week.apply(true, log.pairs.empty(), log.pairs.empty() ? 0 : log.pairs.back().device_ns, p.device_ns);
    const Field& rf = fs[cref];
    if (ref == "utc") {
      sky::UtcTime u;
      try {
        u = sky::parseUtcIso8601(rf.text);
      } catch (const InputError& e) {
        fail(path, no, rf.col, std::string("expected a UTC time in ISO 8601: ") + e.what());
      }
      // TAI = UTC + (TAI - UTC) from ERFA's table; whole days and the day's fraction apart.
      const double days = std::floor(u.jd1 - 2440587.5);
      const double frac = (u.jd1 - 2440587.5 - days) + u.jd2;
      const std::int64_t utcNs = static_cast<std::int64_t>(days) * 86'400'000'000'000LL + std::llround(frac * 86400e9);
      int iy, im, id;
      double fd, dat = 0.0;
      if (eraJd2cal(u.jd1, u.jd2, &iy, &im, &id, &fd) != 0 || eraDat(iy, im, id, fd, &dat) < 0)
        fail(path, no, rf.col, "expected a UTC date ERFA's leap-second table covers, got '" + rf.text + "'");
      p.tai_ns = utcNs + static_cast<std::int64_t>(std::llround(dat * 1e9));
      if (p.tai_ns > kMaxAbsTimeNs || p.tai_ns < -kMaxAbsTimeNs)
        fail(path, no, rf.col, "the UTC time '" + rf.text + "' is beyond +-126 years from 1970");
    } else if (const TimeParse tp = parseTimeNs(rf.text, 1'000'000'000, p.tai_ns); tp != TimeParse::Ok) {
      fail(path, no, rf.col, timeError(tp, ("the " + ref + " time in s").c_str(), rf.text));
    } else if (ref == "gps") {
      p.tai_ns += kGpsToTaiNs;  // both within +-126 years: no overflow
      if (p.tai_ns > kMaxAbsTimeNs)
        fail(path, no, rf.col, "the gps time '" + rf.text + "' is beyond +-126 years as TAI");
    }
    if (ca >= 0) {
      std::int64_t a = 0;
      if (parseTimeNs(fs[ca].text, aScale, a) != TimeParse::Ok || a < 0 || a >= 0xFFFFFFFFLL)
        fail(path, no, fs[ca].col, "expected the accuracy (>= 0, below 4.29 s), got '" + fs[ca].text + "'");
      p.accuracy_ns = static_cast<std::uint32_t>(a);
    }
    if (cc >= 0) {
      const std::string& c = fs[cc].text;
      if (c == "imu")
        p.clock = ClockPair::Clock::Imu;
      else if (c == "stars")
        p.clock = ClockPair::Clock::Stars;
      else if (c == "both")
        p.clock = ClockPair::Clock::Both;
      else
        fail(path, no, fs[cc].col, "expected the clock imu, stars or both, got '" + c + "'");
    }
    log.pairs.push_back(p);
  }
  log.weekRollovers = week.rollovers;
  return log;
}

// ---------------------------------------------------------------------------------------------
// Logs to frames

json ImportSummary::toJson() const {
  auto mat = [](const Mat3& m) {
    json a = json::array();
    for (int r = 0; r < 3; ++r) a.push_back({m(r, 0), m(r, 1), m(r, 2)});
    return a;
  };
  return {{"imu_samples", imuSamples},
          {"imu_format", imuFormat},
          {"imu_layout", imuLayout},
          {"imu_rates", imuRates},
          {"imu_period_s", imuPeriodS},
          {"imu_axes", mat(imuAxes)},
          {"star_frames", starFrames},
          {"stars", stars},
          {"spots", spots},
          {"attitudes", attitudes},
          {"star_layout", starLayout},
          {"star_axes", mat(starAxes)},
          {"clock_pairs", clockPairs},
          {"clock_layout", clockLayout},
          {"frames", frames},
          {"week_rollovers", weekRollovers},
          {"duration_s", durationS}};
}

namespace {
std::uint8_t timeBaseOf(LogClock c) {
  return c == LogClock::Gps ? lk::time_base::kGps : c == LogClock::Tai ? lk::time_base::kTai : lk::time_base::kDevice;
}
/// Linear map from one clock to another through the pairs (first and last), for ordering only.
struct Ordering {
  bool ok = false;
  double a = 0, b = 1;  // other = a + b * this
};

/// Adds --star-offset-ms to every star time. Times are within +-kMaxAbsTimeNs and the offset
/// within +-1e9 ms: the sums fit, and must stay in range.
void shiftStarTimes(const ImportOptions& opt, StarLog& stars) {
  auto shifted = [&](std::int64_t& t, std::size_t line) {
    t += opt.starOffsetNs;
    if (t < -kMaxAbsTimeNs || t > kMaxAbsTimeNs)
      fail(opt.starFile, line, 1,
           "the star time plus --star-offset-ms (" + std::to_string(static_cast<double>(opt.starOffsetNs) * 1e-6) +
               " ms) is beyond +-126 years");
  };
  for (LogStarFrame& f : stars.frames) shifted(f.t_ns, f.line);
  for (LogAttitude& a : stars.attitudes) shifted(a.t_ns, a.line);
}

/// Whether the clock pairs relate a star clock of its own; without, the star log must be on the
/// IMU log's clock.
bool starsOnOwnClock(const ClockLog& clock, const StarLog& stars, const ImuLog& imu, const std::string& starFile) {
  bool starOwnClock = false;
  for (const ClockPair& p : clock.pairs) starOwnClock |= p.clock == ClockPair::Clock::Stars;
  if (!starOwnClock && stars.clock != imu.clock)
    throw InputError(
        starFile + ": its times are on another clock (" +
        std::string(stars.clock == LogClock::Device ? "device"
                    : stars.clock == LogClock::Gps  ? "gps_s"
                                                    : "tai_s") +
        ") than the IMU log's; give clock pairs for the star clock (clock column 'stars') or use one time scale");
  return starOwnClock;
}

/// Star times on the IMU clock for ordering the frames (the receiver maps them exactly): through
/// the first pairs of each clock when the stars have their own.
Ordering starOrdering(const ClockLog& clock, bool starOwnClock) {
  Ordering ord;
  if (!starOwnClock) return ord;
  std::vector<const ClockPair*> si, ii;
  for (const ClockPair& p : clock.pairs) {
    if (p.clock != ClockPair::Clock::Imu) si.push_back(&p);
    if (p.clock != ClockPair::Clock::Stars) ii.push_back(&p);
  }
  if (!si.empty() && !ii.empty()) {
    // tai = s.tai + (t - s.dev); imu dev = i.dev + (tai - i.tai)
    ord.ok = true;
    ord.a = static_cast<double>(si.front()->tai_ns - si.front()->device_ns) -
            static_cast<double>(ii.front()->tai_ns - ii.front()->device_ns);
  }
  return ord;
}

/// The ordering key of a star time: for ordering only, the offset clamped to the time range,
/// the key saturated (tadd) like every time.
struct StarOrderKey {
  explicit StarOrderKey(const Ordering& ord)
      : ok(ord.ok),
        offset(static_cast<std::int64_t>(
            std::clamp(ord.a, -static_cast<double>(kMaxAbsTimeNs), static_cast<double>(kMaxAbsTimeNs)))) {}
  std::int64_t operator()(std::int64_t t) const { return ok ? tadd(t, offset) : t; }
  bool ok;
  std::int64_t offset;
};

/// One encoded frame and its place in the merged stream (key, then order).
struct ImportFrame {
  std::int64_t key;
  int order;
  std::vector<std::uint8_t> bytes;
};

/// The IMU samples as IMU_INCREMENTS frames of 10 samples, keyed by their last sample's time.
/// What is held is bounded: the samples are released once they are in the frames.
void encodeImuBatches(ImuLog& imu, lk::FrameEncoder& enc, std::vector<ImportFrame>& outs) {
  for (std::size_t k = 0; k < imu.samples.size(); k += 10) {
    lk::ImuBatch b;
    b.time_mode = lk::ImuTimeMode::Absolute;
    b.sample_period_ns = static_cast<std::uint32_t>(std::clamp<std::int64_t>(imu.periodNs, 0, 0xFFFFFFFFLL));
    for (std::size_t j = k; j < std::min(k + 10, imu.samples.size()); ++j) {
      const ImuLog::Sample& s = imu.samples[j];
      b.samples.push_back({s.t_ns, s.dtheta, s.dvel, s.status});
    }
    outs.push_back({b.samples.back().tov_ns, 0, enc.encode(b)});
  }
  std::vector<ImuLog::Sample>().swap(imu.samples);
}

/// The star frames as STAR_LIST frames, numbered on from counter.
void encodeStarFrames(const StarLog& stars, const StarOrderKey& starKey, lk::FrameEncoder& enc, std::uint32_t& counter,
                      std::vector<ImportFrame>& outs) {
  for (const LogStarFrame& f : stars.frames) {
    lk::StarList sl;
    sl.frame_counter = counter++;
    sl.exposure_mid_ns = f.t_ns;
    for (const LogStar& s : f.stars) {
      lk::StarObs o;
      o.catalogue = s.code;
      o.catalogue_id = s.id;
      o.u_s = s.u_s;
      o.magnitude = std::isfinite(s.magnitude) ? static_cast<float>(s.magnitude) : 0.0f;
      o.sigma_rad = static_cast<float>(s.sigma);
      o.flags = s.code != 0 ? lk::star_flag::kIdentified : 0;
      sl.stars.push_back(o);
    }
    outs.push_back({starKey(f.t_ns), 1, enc.encode(sl)});
  }
}

/// The attitude records as STAR_ATTITUDE frames, numbered on from counter.
void encodeAttitudes(const StarLog& stars, const StarOrderKey& starKey, lk::FrameEncoder& enc, std::uint32_t& counter,
                     std::vector<ImportFrame>& outs) {
  for (const LogAttitude& a : stars.attitudes) {
    lk::StarAttitude sa;
    sa.frame_counter = counter++;
    sa.exposure_mid_ns = a.t_ns;
    sa.frame = a.frame;
    sa.stars_used = a.stars;
    sa.q_c_s = a.q_c_s;
    sa.cov = {a.cov(0, 0), a.cov(0, 1), a.cov(0, 2), a.cov(1, 1), a.cov(1, 2), a.cov(2, 2)};
    outs.push_back({starKey(a.t_ns), 1, enc.encode(sa)});
  }
}

/// The clock pairs as TIME_SYNC frames: from the IMU's source for the IMU clock, and from the
/// star source for a star clock of its own.
void encodeClockPairs(const ClockLog& clock, bool starOwnClock, const StarOrderKey& starKey, lk::FrameEncoder& imuEnc,
                      lk::FrameEncoder& starEnc, std::vector<ImportFrame>& outs) {
  std::uint32_t pps = 0;
  for (const ClockPair& p : clock.pairs) {
    lk::TimeSync ts;
    ts.device_ns = p.device_ns;
    ts.tai_ns = p.tai_ns;
    ts.pps_counter = pps++;
    ts.accuracy_ns = p.accuracy_ns;
    ts.reference = 0;
    if (p.clock != ClockPair::Clock::Stars) outs.push_back({p.device_ns, -1, imuEnc.encode(ts)});
    if (starOwnClock && p.clock != ClockPair::Clock::Imu)
      outs.push_back({starKey(p.device_ns), -1, starEnc.encode(ts)});
  }
}

/// Records of up to 16 frames each (in key order), receipt time = the frame's time from the
/// first one (monotonic), then the end of the stream. The frames' bytes are released as they go.
std::vector<Record> packRecords(std::vector<ImportFrame>& outs) {
  std::vector<Record> records;
  const std::int64_t key0 = outs.empty() ? 0 : outs.front().key;
  std::int64_t rx = 0;
  Record cur;
  int inCur = 0;
  for (ImportFrame& o : outs) {
    rx = std::max(rx, o.key - key0);
    if (inCur == 0) cur = Record{RecordKind::Stream, rx, {}};
    cur.bytes.insert(cur.bytes.end(), o.bytes.begin(), o.bytes.end());
    std::vector<std::uint8_t>().swap(o.bytes);  // one copy of the frames at a time
    if (++inCur == 16) {
      records.push_back(std::move(cur));
      cur = Record{};  // moved from: the next frame starts a new one (clang-tidy bugprone-use-after-move)
      inCur = 0;
    }
  }
  if (inCur) records.push_back(std::move(cur));
  records.push_back(Record{RecordKind::EndOfStream, rx, {}});
  return records;
}

/// What was imported (the IMU samples counted before they were released).
ImportSummary importSummary(const ImuLog& imu, std::size_t imuSamples, double imuDuration, const StarLog& stars,
                            const ClockLog& clock, std::size_t frames) {
  ImportSummary m;
  m.imuSamples = imuSamples;
  m.imuFormat = imu.format;
  m.imuLayout = imu.layout;
  m.imuRates = imu.rates;
  m.imuPeriodS = static_cast<double>(imu.periodNs) * 1e-9;
  m.imuAxes = imu.axes;
  m.starFrames = stars.frames.size();
  m.attitudes = stars.attitudes.size();
  m.weekRollovers = imu.weekRollovers + stars.weekRollovers + clock.weekRollovers;
  m.stars = stars.stars;
  m.spots = stars.spots;
  m.starLayout = stars.layout;
  m.starAxes = stars.axes;
  m.clockPairs = clock.pairs.size();
  m.clockLayout = clock.layout;
  m.frames = frames;
  m.durationS = imuDuration;
  return m;
}
}  // namespace

ImportedSession importLogs(const ImportOptions& opt, const Scenario& sc) {
  ImuLog imu = readImuLog(opt.imuFile, opt.imu);
  StarLog stars = readStarLog(opt.starFile, opt.stars);
  ClockLog clock;
  if (!opt.syncFile.empty()) clock = readClockLog(opt.syncFile);
  shiftStarTimes(opt, stars);
  const bool starOwnClock = starsOnOwnClock(clock, stars, imu, opt.starFile);
  const StarOrderKey starKey(starOrdering(clock, starOwnClock));

  std::vector<ImportFrame> outs;
  lk::FrameEncoder imuEnc(1, timeBaseOf(imu.clock));
  lk::FrameEncoder starEnc(starOwnClock ? 2 : 1, timeBaseOf(stars.clock));
  const std::size_t imuSamples = imu.samples.size();
  const double imuDuration = static_cast<double>(imu.samples.back().t_ns - imu.samples.front().t_ns) * 1e-9;
  encodeImuBatches(imu, imuEnc, outs);
  std::uint32_t counter = 0;
  encodeStarFrames(stars, starKey, starEnc, counter, outs);
  encodeAttitudes(stars, starKey, starEnc, counter, outs);
  encodeClockPairs(clock, starOwnClock, starKey, imuEnc, starEnc, outs);
  std::stable_sort(outs.begin(), outs.end(), [](const ImportFrame& a, const ImportFrame& b) {
    return a.key != b.key ? a.key < b.key : a.order < b.order;
  });

  ImportedSession s;
  const LiveOptions lo = LivePipeline::optionsFor(sc);
  s.header = LivePipeline::header(sc, lo, "import:" + opt.imuFile);
  s.records = packRecords(outs);
  s.summary = importSummary(imu, imuSamples, imuDuration, stars, clock, outs.size());
  s.header["import"] = s.summary.toJson();
  s.header["import"]["files"] = {{"imu", opt.imuFile}, {"stars", opt.starFile}, {"sync", opt.syncFile}};
  return s;
}

ImportSummary importLogsToRecording(const ImportOptions& opt, const Scenario& sc, const std::string& out) {
  ImportedSession s = importLogs(opt, sc);
  RecordingWriter w(out, s.header);
  bool ok = !w.failed();
  for (std::size_t k = 0; k < s.records.size() && ok; ++k)
    ok = w.append(s.records[k].kind, s.records[k].rx_ns, s.records[k].bytes.data(), s.records[k].bytes.size());
  ok = w.close() && ok;
  if (!ok) {
    // The logs are still there: no partial recording is left to be mistaken for a cut session.
    const std::string why = w.error();
    w.removeFile();
    throw InputError(why + " (" + std::to_string(w.keptRecords()) + " of " + std::to_string(s.records.size()) +
                     " records); the incomplete recording was removed");
  }
  return s.summary;
}

}  // namespace starcal::live
