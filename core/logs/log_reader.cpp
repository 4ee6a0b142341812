// SPDX-License-Identifier: GPL-3.0-or-later
#include "logs/log_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <string_view>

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

/// A field of a line without a copy: the text and its 1-based column.
struct FieldView {
  std::string_view text;
  int col = 0;
};
/// Splits a line at blanks, tabs, commas and semicolons, remembering where each field starts
/// (out is reused: no allocation per line once it has grown).
void splitViews(std::string_view line, std::vector<FieldView>& out) {
  out.clear();
  std::size_t i = 0;
  const auto sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t s = i;
    while (i < line.size() && !sep(line[i])) ++i;
    out.push_back({line.substr(s, i - s), static_cast<int>(s) + 1});
  }
}

/// splitViews with the fields copied.
std::vector<Field> split(const std::string& line) {
  std::vector<FieldView> v;
  splitViews(line, v);
  std::vector<Field> out;
  out.reserve(v.size());
  for (const FieldView& f : v) out.push_back({std::string(f.text), f.col});
  return out;
}

bool isComment(std::string_view line) {
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == '\r') continue;
    return c == '#' || c == '%';
  }
  return true;  // blank
}

[[noreturn]] void fail(const std::string& file, std::size_t line, int col, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
}

bool parseDouble(std::string_view s, double& v) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

bool isNumber(std::string_view s) {
  double v;
  return parseDouble(s, v);
}

/// Decimal text in unit `scale` ns per unit to integer ns, exactly for plain decimals (an
/// exponent goes through long double).
bool parseTimeNs(std::string_view s, std::int64_t scale, std::int64_t& out) {
  if (s.empty()) return false;
  std::size_t i = 0;
  bool neg = false;
  if (s[i] == '+' || s[i] == '-') neg = s[i++] == '-';
  i128 mant = 0;
  int frac = 0, digits = 0;
  bool dot = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      if (digits < 30) {
        mant = mant * 10 + (c - '0');
        ++digits;
        if (dot) ++frac;
      } else if (!dot) {
        return false;
      }
    } else if (c == '.' && !dot) {
      dot = true;
    } else if (c == 'e' || c == 'E') {
      long double v = 0;
      try {
        v = std::stold(std::string(s));
      } catch (...) {
        return false;
      }
      const long double ns = v * static_cast<long double>(scale);
      if (!(std::fabs(ns) < 9.2e18L)) return false;
      out = static_cast<std::int64_t>(std::llround(static_cast<double>(ns)));
      return true;
    } else {
      return false;
    }
  }
  if (digits == 0) return false;
  i128 p10 = 1;
  for (int k = 0; k < frac; ++k) p10 *= 10;
  const i128 num = mant * scale;
  i128 q = num / p10;
  if ((num % p10) * 2 >= p10) ++q;
  if (q > static_cast<i128>(std::numeric_limits<std::int64_t>::max())) return false;
  out = static_cast<std::int64_t>(neg ? -q : q);
  return true;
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

/// Reads the lines of a file (InputError naming it when it cannot be opened).
std::vector<std::string> readLines(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(std::string(what) + " " + path + ": cannot open the file");
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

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
  std::string path;
  std::FILE* f = nullptr;
  std::uint64_t size = 0, consumed = 0;
  bool requireIncreasing = true;
  // The first lines (read whole, for the layout), then the file in chunks.
  std::vector<std::string> head;
  std::size_t headNext = 0;
  std::vector<char> buf;
  std::size_t bufPos = 0, bufEnd = 0;
  bool eof = false;
  std::string carry;  // a line cut by the end of a chunk
  std::size_t lineNo = 0;
  bool skipNonNumeric = false;
  ImuColumns c;
  ImuLog info;
  std::vector<FieldView> fs;
  std::int64_t lastT = 0;
  bool haveLast = false;

  ~Impl() {
    if (f) std::fclose(f);
  }
  /// The next physical line of the file (after the head lines); false at its end.
  bool fileLine(std::string_view& out) {
    for (;;) {
      if (bufPos < bufEnd) {
        const char* b = buf.data() + bufPos;
        const void* nl = std::memchr(b, '\n', bufEnd - bufPos);
        if (nl) {
          const std::size_t n = static_cast<std::size_t>(static_cast<const char*>(nl) - b);
          bufPos += n + 1;
          consumed += n + 1;
          if (carry.empty()) {
            out = std::string_view(b, n);
          } else {
            carry.append(b, n);
            tmp.swap(carry);
            carry.clear();
            out = tmp;
          }
          return true;
        }
        carry.append(b, bufEnd - bufPos);
        consumed += bufEnd - bufPos;
        bufPos = bufEnd;
      }
      if (eof) {
        if (carry.empty()) return false;
        tmp.swap(carry);
        carry.clear();
        out = tmp;
        return true;
      }
      bufEnd = std::fread(buf.data(), 1, buf.size(), f);
      bufPos = 0;
      if (bufEnd < buf.size()) eof = true;
    }
  }
  std::string tmp;
  bool nextLine(std::string_view& out) {
    if (headNext < head.size()) {
      out = head[headNext++];
      ++lineNo;
      return true;
    }
    if (!fileLine(out)) return false;
    ++lineNo;
    return true;
  }
};

ImuLogStream::ImuLogStream(const std::string& path, const ImuLogOptions& opt, bool requireIncreasingTimes)
    : d_(std::make_unique<Impl>()) {
  Impl& d = *d_;
  d.path = path;
  d.requireIncreasing = requireIncreasingTimes;
  d.f = std::fopen(path.c_str(), "rb");
  if (!d.f) throw InputError("IMU log " + path + ": cannot open the file");
  if (std::fseek(d.f, 0, SEEK_END) == 0) {
    const long sz = std::ftell(d.f);
    d.size = sz > 0 ? static_cast<std::uint64_t>(sz) : 0;
    std::fseek(d.f, 0, SEEK_SET);
  }
  d.buf.resize(std::size_t(1) << 20);
  // The head: every line up to the 60th content line (the layout looks at no more than 50).
  {
    std::string_view l;
    std::size_t content = 0;
    while (content < 60 && d.fileLine(l)) {
      d.head.emplace_back(l);
      if (!isComment(d.head.back())) ++content;
    }
  }
  const std::vector<std::string>& lines = d.head;
  ImuLog& log = d.info;
  log.file = path;
  std::size_t i = 0;
  auto nextContent = [&](std::size_t from) {
    while (from < lines.size() && isComment(lines[from])) ++from;
    return from;
  };
  i = nextContent(0);
  if (i >= lines.size()) throw InputError(path + ": the IMU log has no data");
  std::vector<Field> first = split(lines[i]);
  const bool header = !first.empty() && !isNumber(first[0].text);
  std::string layout;
  std::size_t headerLine = i + 1;
  Mat3 layoutAxes = Mat3::Identity();
  std::string format = opt.format;
  if (!opt.columns.empty()) {
    layout = opt.columns;
    format = "columns";
    while (i < lines.size() &&
           (isComment(lines[i]) || (!split(lines[i]).empty() && !isNumber(split(lines[i])[0].text))))
      ++i;
    d.skipNonNumeric = i >= lines.size();  // the skipping goes on past the head
    headerLine = 0;
  } else if (format == "kf-gins" || format == "psins") {
    layout = format == "kf-gins" ? kKfGinsLayout : kPsinsLayout;
    if (format == "kf-gins") layoutAxes = parseAxisMap("frd", "kf-gins");
    if (header) ++i;
    headerLine = 0;
  } else if (format == "starcal" || (format == "auto" && header)) {
    if (!header)
      fail(path, i + 1, 1, "expected a header line of name[unit] columns, e.g. " + std::string(kKfGinsLayout));
    layout = lines[i];
    format = "starcal";
    ++i;
  } else if (format == "auto") {
    // Headerless: KF-GINS (time first) or PSINS [wm vm t] (time last).
    std::vector<std::vector<double>> rows;
    for (std::size_t k = i; k < lines.size() && rows.size() < 50; ++k) {
      if (isComment(lines[k])) continue;
      const std::vector<Field> fs = split(lines[k]);
      if (fs.size() != 7)
        fail(path, k + 1, 1,
             "expected a header line, or the 7 columns of a KF-GINS or PSINS file, got " + std::to_string(fs.size()) +
                 " fields");
      std::vector<double> r(7);
      for (int c = 0; c < 7; ++c)
        if (!parseDouble(fs[c].text, r[c])) fail(path, k + 1, fs[c].col, "expected a number, got '" + fs[c].text + "'");
      rows.push_back(r);
    }
    const int t0 = steadyTimeColumn(rows, 0), t6 = steadyTimeColumn(rows, 6);
    if (t0 == t6)
      fail(path, i + 1, 1,
           "cannot tell a KF-GINS file (time first) from a PSINS file (time last): give --imu-format or --imu-columns");
    format = t0 ? "kf-gins" : "psins";
    layout = t0 ? kKfGinsLayout : kPsinsLayout;
    if (t0) layoutAxes = parseAxisMap("frd", "kf-gins");
    headerLine = 0;
  } else {
    throw InputError("IMU format '" + format + "': expected auto, starcal, kf-gins or psins");
  }
  const std::string where = headerLine ? path : std::string(format == "columns" ? "--imu-columns" : format.c_str());
  d.c = imuColumns(parseHeader(split(layout), where, headerLine ? headerLine : 1), where, headerLine ? headerLine : 1);
  log.layout = layout;
  log.format = format;
  log.clock = d.c.clock;
  log.rates = d.c.rates;
  log.axes = opt.axes ? *opt.axes : layoutAxes;
  d.headNext = i;
  d.lineNo = i;
}

ImuLogStream::~ImuLogStream() = default;

const ImuLog& ImuLogStream::info() const { return d_->info; }
std::uint64_t ImuLogStream::bytesRead() const {
  const Impl& d = *d_;
  std::uint64_t headBytes = 0;
  for (std::size_t k = d.headNext; k < d.head.size(); ++k) headBytes += d.head[k].size() + 1;
  return d.consumed > headBytes ? d.consumed - headBytes : 0;
}
std::uint64_t ImuLogStream::fileSize() const { return d_->size; }

std::uint64_t ImuLogStream::maxSamples() const {
  // The lines of the file: a pass of its own (memchr over 1 MB chunks).
  std::FILE* f = std::fopen(d_->path.c_str(), "rb");
  if (!f) throw InputError("IMU log " + d_->path + ": cannot open the file");
  std::vector<char> b(std::size_t(1) << 20);
  std::uint64_t n = 0;
  char last = '\n';
  for (;;) {
    const std::size_t got = std::fread(b.data(), 1, b.size(), f);
    if (got == 0) break;
    for (const char* p = b.data(); (p = static_cast<const char*>(std::memchr(p, '\n', b.data() + got - p))); ++p) ++n;
    last = b[got - 1];
  }
  std::fclose(f);
  return n + (last != '\n' ? 1 : 0);
}

bool ImuLogStream::next(Sample& s) {
  Impl& d = *d_;
  const ImuColumns& c = d.c;
  const ImuLog& log = d.info;
  const std::string& path = d.path;
  std::string_view line;
  for (;;) {
    if (!d.nextLine(line)) return false;
    if (isComment(line)) continue;
    splitViews(line, d.fs);
    if (d.skipNonNumeric) {
      if (!d.fs.empty() && !isNumber(d.fs[0].text)) continue;
      d.skipNonNumeric = false;
    }
    break;
  }
  const std::vector<FieldView>& fs = d.fs;
  const std::size_t ln = d.lineNo;
  if (fs.size() != c.n)
    fail(path, ln, fs.empty() ? 1 : fs.back().col,
         "expected " + std::to_string(c.n) + " fields (" + log.layout + "), got " + std::to_string(fs.size()));
  s.line = ln;
  s.status = 0;
  if (!parseTimeNs(fs[c.t].text, c.tScale, s.t_ns))
    fail(path, ln, fs[c.t].col, "expected the time t (a number), got '" + std::string(fs[c.t].text) + "'");
  if (d.requireIncreasing && d.haveLast && s.t_ns <= d.lastT)
    fail(path, ln, fs[c.t].col, "expected a time after the previous sample's, got '" + std::string(fs[c.t].text) + "'");
  d.lastT = s.t_ns;
  d.haveLast = true;
  double v[6];
  for (int a = 0; a < 6; ++a) {
    const int col = c.rates ? c.rate[a] : c.inc[a];
    if (!parseDouble(fs[col].text, v[a]))
      fail(path, ln, fs[col].col,
           "expected a number (column " + std::to_string(col + 1) + "), got '" + std::string(fs[col].text) + "'");
    v[a] *= c.rates ? c.kRate[a] : c.kInc[a];
  }
  if (c.status >= 0) {
    double st;
    if (!parseDouble(fs[c.status].text, st) || st < 0 || st != std::floor(st) || st > 4294967295.0)
      fail(path, ln, fs[c.status].col,
           "expected the status as an unsigned integer, got '" + std::string(fs[c.status].text) + "'");
    s.status = static_cast<std::uint32_t>(st);
  }
  s.a = log.axes * Vec3(v[0], v[1], v[2]);
  s.b = log.axes * Vec3(v[3], v[4], v[5]);
  return true;
}

ImuLog readImuLog(const std::string& path, const ImuLogOptions& opt) {
  ImuLogStream st(path, opt);
  ImuLog log = st.info();
  std::vector<Vec3> rateW, rateF;  // rates (when rates), before integration
  ImuLogStream::Sample r;
  while (st.next(r)) {
    ImuLog::Sample s;
    s.t_ns = r.t_ns;
    s.status = r.status;
    if (log.rates) {
      rateW.push_back(r.a);
      rateF.push_back(r.b);
    } else {
      s.dtheta = r.a;
      s.dvel = r.b;
    }
    log.samples.push_back(s);
  }
  if (log.samples.size() < 2) throw InputError(path + ": the IMU log has fewer than 2 samples");
  std::vector<std::int64_t> d;
  for (std::size_t k = 1; k < log.samples.size(); ++k) d.push_back(log.samples[k].t_ns - log.samples[k - 1].t_ns);
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  log.periodNs = d[d.size() / 2];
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
/// The attitude table of a tracker that outputs attitude (docs/formats.md, "Attitude records").
/// lines[i] is the first line after the header; cols the parsed header.
void readAttitudeTable(const std::string& path, const std::vector<std::string>& lines, std::size_t i,
                       const std::vector<Column>& cols, const std::string& where, std::size_t hl, StarLog& log) {
  static const char* kCov[6] = {"c_xx", "c_xy", "c_xz", "c_yy", "c_yz", "c_zz"};
  static const char* kSig[3] = {"sigma_x", "sigma_y", "sigma_z"};
  int ct = -1, cq[4] = {-1, -1, -1, -1}, cc[6] = {-1, -1, -1, -1, -1, -1}, csg[3] = {-1, -1, -1}, cf = -1, cn = -1;
  std::int64_t tScale = 1;
  double kCovU[6] = {1, 1, 1, 1, 1, 1}, kSigU[3] = {1, 1, 1};
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const Column& col = cols[k];
    const int kk = static_cast<int>(k);
    bool known = false;
    if (col.name == "t" || col.name == "time") {
      if (!timeUnit(col.unit, tScale, log.clock))
        fail(where, hl, col.col, "expected the time unit " + std::string(kTimeUnits) + ", got '" + col.unit + "'");
      ct = kk;
      known = true;
    }
    for (int a = 0; a < 4; ++a)
      if (col.name == std::string("q_") + "wxyz"[a]) {
        if (!col.unit.empty() && col.unit != "1")
          fail(where, hl, col.col, "expected a quaternion component without a unit, got '[" + col.unit + "]'");
        cq[a] = kk;
        known = true;
      }
    for (int a = 0; a < 6; ++a)
      if (col.name == kCov[a]) {
        if (col.unit == "rad2" || col.unit == "rad^2")
          kCovU[a] = 1.0;
        else if (col.unit == "arcsec2" || col.unit == "arcsec^2")
          kCovU[a] = kArcsecR * kArcsecR;
        else if (col.unit == "urad2" || col.unit == "urad^2")
          kCovU[a] = 1e-12;
        else
          fail(where, hl, col.col,
               std::string("expected the covariance unit rad2, urad2 or arcsec2 for ") + kCov[a] + ", got '" +
                   col.unit + "'");
        cc[a] = kk;
        known = true;
      }
    for (int a = 0; a < 3; ++a)
      if (col.name == kSig[a]) {
        if (!angleUnit(col.unit, kSigU[a]))
          fail(where, hl, col.col,
               std::string("expected an angle unit for ") + kSig[a] + " (rad, mrad, urad, deg, arcsec), got '" +
                   col.unit + "'");
        csg[a] = kk;
        known = true;
      }
    if (col.name == "frame") {
      cf = kk;
      known = true;
    }
    if (col.name == "stars") {
      cn = kk;
      known = true;
    }
    if (col.name == "skip") known = true;
    if (!known)
      fail(
          where, hl, col.col,
          "expected an attitude column t, q_w, q_x, q_y, q_z, c_xx ... c_zz, sigma_x|y|z, frame, stars or skip, got '" +
              col.name + "'");
  }
  if (ct < 0) fail(where, hl, 1, "expected a time column t[unit]");
  for (int a = 0; a < 4; ++a)
    if (cq[a] < 0)
      fail(where, hl, 1, std::string("expected the quaternion column q_") + "wxyz"[a] + " (C_c_s, scalar first)");
  const bool anyCov = cc[0] >= 0 || cc[1] >= 0 || cc[2] >= 0 || cc[3] >= 0 || cc[4] >= 0 || cc[5] >= 0;
  const bool anySig = csg[0] >= 0 || csg[1] >= 0 || csg[2] >= 0;
  if (anyCov && anySig)
    fail(where, hl, 1, "expected either the covariance c_xx ... c_zz or the sigmas sigma_x|y|z, got both");
  if (!anyCov && !anySig)
    fail(where, hl, 1,
         "expected the attitude's covariance (c_xx c_xy c_xz c_yy c_yz c_zz) or its sigmas (sigma_x sigma_y sigma_z)");
  for (int a = 0; a < 6 && anyCov; ++a)
    if (cc[a] < 0) fail(where, hl, 1, std::string("expected the covariance column ") + kCov[a]);
  for (int a = 0; a < 3 && anySig; ++a)
    if (csg[a] < 0) fail(where, hl, 1, std::string("expected the sigma column ") + kSig[a]);
  const Quat qAxes(log.axes.transpose());  // C_dev_s (v_s = axes v_dev)
  for (; i < lines.size(); ++i) {
    if (isComment(lines[i])) continue;
    const std::vector<Field> fs = split(lines[i]);
    if (fs.size() != cols.size())
      fail(
          path, i + 1, fs.empty() ? 1 : fs.back().col,
          "expected " + std::to_string(cols.size()) + " fields (" + log.layout + "), got " + std::to_string(fs.size()));
    LogAttitude a;
    if (!parseTimeNs(fs[ct].text, tScale, a.t_ns))
      fail(path, i + 1, fs[ct].col, "expected the time t (a number), got '" + fs[ct].text + "'");
    if (!log.attitudes.empty() && a.t_ns <= log.attitudes.back().t_ns)
      fail(path, i + 1, fs[ct].col,
           "expected a time after the previous record's (one attitude per time, in time order), got '" + fs[ct].text +
               "'");
    double q[4];
    for (int k = 0; k < 4; ++k)
      if (!parseDouble(fs[cq[k]].text, q[k]))
        fail(path, i + 1, fs[cq[k]].col,
             std::string("expected q_") + "wxyz"[k] + " (a number), got '" + fs[cq[k]].text + "'");
    const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::abs(qn - 1.0) <= 1e-6))
      fail(path, i + 1, fs[cq[0]].col, "expected a unit quaternion (|q| = 1 to 1e-6), got |q| = " + std::to_string(qn));
    const Quat qdev(q[0] / qn, q[1] / qn, q[2] / qn, q[3] / qn);  // C_c_dev
    a.q_c_s = (qdev * qAxes).normalized();                        // C_c_s = C_c_dev C_dev_s
    Mat3 c = Mat3::Zero();
    if (anyCov) {
      const int ij[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
      for (int k = 0; k < 6; ++k) {
        double v;
        if (!parseDouble(fs[cc[k]].text, v))
          fail(path, i + 1, fs[cc[k]].col,
               std::string("expected ") + kCov[k] + " (a number), got '" + fs[cc[k]].text + "'");
        c(ij[k][0], ij[k][1]) = c(ij[k][1], ij[k][0]) = v * kCovU[k];
      }
    } else {
      for (int k = 0; k < 3; ++k) {
        double v;
        if (!parseDouble(fs[csg[k]].text, v) || !(v > 0))
          fail(path, i + 1, fs[csg[k]].col, std::string("expected ") + kSig[k] + " > 0, got '" + fs[csg[k]].text + "'");
        c(k, k) = v * kSigU[k] * v * kSigU[k];
      }
    }
    const Eigen::LLT<Mat3> llt(c);
    if (llt.info() != Eigen::Success || !(c.diagonal().minCoeff() > 0))
      fail(path, i + 1, fs[anyCov ? cc[0] : csg[0]].col,
           "expected a positive-definite covariance of the attitude error");
    if (!(c.diagonal().maxCoeff() < 1.0))
      fail(path, i + 1, fs[anyCov ? cc[0] : csg[0]].col, "expected an attitude sigma below 1 rad (is the unit right?)");
    a.cov = log.axes * c * log.axes.transpose();
    if (cf >= 0) {
      std::string f = fs[cf].text;
      std::transform(f.begin(), f.end(), f.begin(), [](unsigned char ch) { return std::tolower(ch); });
      if (f == "gcrs" || f == "icrs" || f == "1")
        a.frame = lk::attitude_frame::kGcrs;
      else if (f == "simple-inertial" || f == "0")
        a.frame = lk::attitude_frame::kSimpleInertial;
      else
        fail(path, i + 1, fs[cf].col, "expected the frame gcrs (1) or simple-inertial (0), got '" + fs[cf].text + "'");
    }
    if (cn >= 0) {
      double v;
      if (!parseDouble(fs[cn].text, v) || v < 0 || v > 65535 || v != std::floor(v))
        fail(path, i + 1, fs[cn].col, "expected the number of stars used (0 to 65535), got '" + fs[cn].text + "'");
      a.stars = static_cast<std::uint16_t>(v);
    }
    log.attitudes.push_back(a);
  }
  if (log.attitudes.empty()) throw InputError(path + ": the attitude log has no records");
}
}  // namespace

StarLog readStarLog(const std::string& path, const StarLogOptions& opt) {
  const std::vector<std::string> lines = readLines(path, "star log");
  StarLog log;
  log.file = path;
  log.axes = opt.axes ? *opt.axes : Mat3::Identity();
  std::size_t i = 0;
  while (i < lines.size() && isComment(lines[i])) ++i;
  if (i >= lines.size()) throw InputError(path + ": the star log has no data");
  std::string layout = opt.columns;
  std::size_t hl = 1;
  std::string where = "--star-columns";
  if (layout.empty()) {
    const std::vector<Field> fs = split(lines[i]);
    if (fs.empty() || isNumber(fs[0].text))
      fail(path, i + 1, 1,
           "expected a header line, e.g. t[s] code id u_x u_y u_z sigma[arcsec] mag (or give --star-columns)");
    layout = lines[i];
    hl = i + 1;
    where = path;
    ++i;
  } else {
    while (i < lines.size() &&
           (isComment(lines[i]) || (!split(lines[i]).empty() && !isNumber(split(lines[i])[0].text))))
      ++i;
  }
  log.layout = layout;
  const std::vector<Column> cols = parseHeader(split(layout), where, hl);
  for (const Column& col : cols)
    if (col.name == "q_w" || col.name == "q_x" || col.name == "q_y" || col.name == "q_z") {
      readAttitudeTable(path, lines, i, cols, where, hl, log);
      return log;
    }
  int ct = -1, cc = -1, ci = -1, cu[3] = {-1, -1, -1}, cs = -1, cm = -1;
  std::int64_t tScale = 1;
  double kSigma = 1.0;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const Column& col = cols[k];
    const int kk = static_cast<int>(k);
    if (col.name == "t" || col.name == "time") {
      if (!timeUnit(col.unit, tScale, log.clock))
        fail(where, hl, col.col, "expected the time unit " + std::string(kTimeUnits) + ", got '" + col.unit + "'");
      ct = kk;
    } else if (col.name == "code" || col.name == "catalogue" || col.name == "catalog") {
      cc = kk;
    } else if (col.name == "id") {
      ci = kk;
    } else if (col.name.size() == 3 && col.name.compare(0, 2, "u_") == 0 && axisIndex(col.name[2]) >= 0) {
      cu[axisIndex(col.name[2])] = kk;
    } else if (col.name == "sigma") {
      if (!angleUnit(col.unit, kSigma))
        fail(where, hl, col.col,
             "expected an angle unit for sigma (rad, mrad, urad, deg, arcsec), got '" + col.unit + "'");
      cs = kk;
    } else if (col.name == "mag" || col.name == "magnitude") {
      cm = kk;
    } else if (col.name != "skip") {
      fail(where, hl, col.col,
           "expected a column t, code, id, u_x, u_y, u_z, sigma, mag or skip, got '" + col.name + "'");
    }
  }
  if (ct < 0) fail(where, hl, 1, "expected a time column t[unit]");
  for (int a = 0; a < 3; ++a)
    if (cu[a] < 0)
      fail(where, hl, 1,
           std::string("expected a column u_") + "xyz"[a] + " (the unit vector in the star-sensor frame)");
  if (ci >= 0 && cc < 0)
    fail(where, hl, cols[ci].col, "expected a code column with the id column (0 none, 1 HIP, 2 HR, 3 TYC, 255 row)");
  for (; i < lines.size(); ++i) {
    if (isComment(lines[i])) continue;
    const std::vector<Field> fs = split(lines[i]);
    if (fs.size() != cols.size())
      fail(path, i + 1, fs.empty() ? 1 : fs.back().col,
           "expected " + std::to_string(cols.size()) + " fields (" + layout + "), got " + std::to_string(fs.size()));
    std::int64_t t = 0;
    if (!parseTimeNs(fs[ct].text, tScale, t))
      fail(path, i + 1, fs[ct].col, "expected the time t (a number), got '" + fs[ct].text + "'");
    if (!log.frames.empty() && t < log.frames.back().t_ns)
      fail(path, i + 1, fs[ct].col,
           "expected a time at or after the previous line's (frames in time order), got '" + fs[ct].text + "'");
    if (log.frames.empty() || log.frames.back().t_ns != t) log.frames.push_back({t, {}});
    if (fs[cu[0]].text == "-") continue;  // a frame with no star
    LogStar s;
    if (cc >= 0) {
      std::string code = fs[cc].text;
      std::transform(code.begin(), code.end(), code.begin(), [](unsigned char ch) { return std::tolower(ch); });
      double v;
      if (code == "none" || code == "-")
        s.code = 0;
      else if (code == "hip")
        s.code = 1;
      else if (code == "hr")
        s.code = 2;
      else if (code == "tyc")
        s.code = 3;
      else if (code == "row")
        s.code = 255;
      else if (parseDouble(code, v) && (v == 0 || v == 1 || v == 2 || v == 3 || v == 255))
        s.code = static_cast<std::uint8_t>(v);
      else
        fail(path, i + 1, fs[cc].col,
             "expected the catalogue code 0 (none), 1 (HIP), 2 (HR), 3 (TYC) or 255 (row), got '" + fs[cc].text + "'");
    }
    if (ci >= 0 && s.code != 0) {
      const std::string& id = fs[ci].text;
      const auto d1 = id.find('-');
      double v;
      if (s.code == 3 && d1 != std::string::npos && d1 > 0) {
        const auto d2 = id.find('-', d1 + 1);
        double a, b, cnum;
        if (d2 == std::string::npos || !parseDouble(id.substr(0, d1), a) ||
            !parseDouble(id.substr(d1 + 1, d2 - d1 - 1), b) || !parseDouble(id.substr(d2 + 1), cnum) || a < 0 ||
            a > 9999 || b < 0 || b > 99999 || cnum < 0 || cnum > 9)
          fail(path, i + 1, fs[ci].col, "expected a Tycho-2 id TYC1-TYC2-TYC3, got '" + id + "'");
        s.id = static_cast<std::uint32_t>(a * 100000 + b * 10 + cnum);
      } else if (parseDouble(id, v) && v >= 0 && v <= 4294967295.0 && v == std::floor(v)) {
        s.id = static_cast<std::uint32_t>(v);
      } else {
        fail(path, i + 1, fs[ci].col, "expected the catalogue id (an unsigned integer), got '" + id + "'");
      }
    }
    Vec3 u;
    for (int a = 0; a < 3; ++a)
      if (!parseDouble(fs[cu[a]].text, u[a]))
        fail(path, i + 1, fs[cu[a]].col,
             std::string("expected u_") + "xyz"[a] + " (a number), got '" + fs[cu[a]].text + "'");
    const double n = u.norm();
    if (!(std::abs(n - 1.0) < 1e-3))
      fail(path, i + 1, fs[cu[0]].col,
           "expected a unit vector u_x u_y u_z (|u| = 1 to 1e-3), got |u| = " + std::to_string(n));
    s.u_s = log.axes * (u / n);
    if (cs >= 0) {
      double v;
      if (!parseDouble(fs[cs].text, v) || v < 0)
        fail(path, i + 1, fs[cs].col, "expected sigma >= 0, got '" + fs[cs].text + "'");
      s.sigma = v * kSigma;
    }
    s.magnitude = std::numeric_limits<double>::quiet_NaN();
    if (cm >= 0 && fs[cm].text != "-") {
      double v;
      if (!parseDouble(fs[cm].text, v))
        fail(path, i + 1, fs[cm].col, "expected the magnitude (a number or -), got '" + fs[cm].text + "'");
      s.magnitude = v;
    }
    if (s.code == 0)
      ++log.spots;
    else
      ++log.stars;
    log.frames.back().stars.push_back(s);
  }
  if (log.frames.empty()) throw InputError(path + ": the star log has no frames");
  return log;
}

// ---------------------------------------------------------------------------------------------
// Clock pairs

ClockLog readClockLog(const std::string& path) {
  const std::vector<std::string> lines = readLines(path, "clock log");
  ClockLog log;
  log.file = path;
  std::size_t i = 0;
  while (i < lines.size() && isComment(lines[i])) ++i;
  if (i >= lines.size()) throw InputError(path + ": the clock log has no data");
  const std::vector<Field> hf = split(lines[i]);
  if (hf.empty() || isNumber(hf[0].text))
    fail(path, i + 1, 1, "expected a header line, e.g. device[s] tai[s] accuracy[ns]");
  log.layout = lines[i];
  const std::size_t hl = i + 1;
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
  for (++i; i < lines.size(); ++i) {
    if (isComment(lines[i])) continue;
    const std::vector<Field> fs = split(lines[i]);
    if (fs.size() != cols.size())
      fail(
          path, i + 1, fs.empty() ? 1 : fs.back().col,
          "expected " + std::to_string(cols.size()) + " fields (" + log.layout + "), got " + std::to_string(fs.size()));
    ClockPair p;
    if (!parseTimeNs(fs[cd].text, dScale, p.device_ns))
      fail(path, i + 1, fs[cd].col, "expected the device time (a number), got '" + fs[cd].text + "'");
    const Field& rf = fs[cref];
    if (ref == "utc") {
      sky::UtcTime u;
      try {
        u = sky::parseUtcIso8601(rf.text);
      } catch (const InputError& e) {
        fail(path, i + 1, rf.col, std::string("expected a UTC time in ISO 8601: ") + e.what());
      }
      // TAI = UTC + (TAI - UTC) from ERFA's table; whole days and the day's fraction apart.
      const double days = std::floor(u.jd1 - 2440587.5);
      const double frac = (u.jd1 - 2440587.5 - days) + u.jd2;
      const std::int64_t utcNs = static_cast<std::int64_t>(days) * 86'400'000'000'000LL + std::llround(frac * 86400e9);
      int iy, im, id;
      double fd, dat = 0.0;
      if (eraJd2cal(u.jd1, u.jd2, &iy, &im, &id, &fd) != 0 || eraDat(iy, im, id, fd, &dat) < 0)
        fail(path, i + 1, rf.col, "expected a UTC date ERFA's leap-second table covers, got '" + rf.text + "'");
      p.tai_ns = utcNs + static_cast<std::int64_t>(std::llround(dat * 1e9));
    } else if (!parseTimeNs(rf.text, 1'000'000'000, p.tai_ns)) {
      fail(path, i + 1, rf.col, "expected the " + ref + " time in s (a number), got '" + rf.text + "'");
    } else if (ref == "gps") {
      p.tai_ns += kGpsToTaiNs;
    }
    if (ca >= 0) {
      std::int64_t a = 0;
      if (!parseTimeNs(fs[ca].text, aScale, a) || a < 0 || a >= 0xFFFFFFFFLL)
        fail(path, i + 1, fs[ca].col, "expected the accuracy (>= 0, below 4.29 s), got '" + fs[ca].text + "'");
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
        fail(path, i + 1, fs[cc].col, "expected the clock imu, stars or both, got '" + c + "'");
    }
    log.pairs.push_back(p);
  }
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
}  // namespace

ImportedSession importLogs(const ImportOptions& opt, const Scenario& sc) {
  const ImuLog imu = readImuLog(opt.imuFile, opt.imu);
  StarLog stars = readStarLog(opt.starFile, opt.stars);
  ClockLog clock;
  if (!opt.syncFile.empty()) clock = readClockLog(opt.syncFile);
  for (LogStarFrame& f : stars.frames) f.t_ns += opt.starOffsetNs;
  for (LogAttitude& a : stars.attitudes) a.t_ns += opt.starOffsetNs;

  bool starOwnClock = false;
  for (const ClockPair& p : clock.pairs) starOwnClock |= p.clock == ClockPair::Clock::Stars;
  if (!starOwnClock && stars.clock != imu.clock)
    throw InputError(
        opt.starFile + ": its times are on another clock (" +
        std::string(stars.clock == LogClock::Device ? "device"
                    : stars.clock == LogClock::Gps  ? "gps_s"
                                                    : "tai_s") +
        ") than the IMU log's; give clock pairs for the star clock (clock column 'stars') or use one time scale");
  // Star times on the IMU clock for ordering the frames (the receiver maps them exactly).
  Ordering ord;
  if (starOwnClock) {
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
  }
  auto starKey = [&](std::int64_t t) { return ord.ok ? t + static_cast<std::int64_t>(ord.a) : t; };

  struct Out {
    std::int64_t key;
    int order;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Out> outs;
  lk::FrameEncoder imuEnc(1, timeBaseOf(imu.clock));
  lk::FrameEncoder starEnc(starOwnClock ? 2 : 1, timeBaseOf(stars.clock));
  for (std::size_t k = 0; k < imu.samples.size(); k += 10) {
    lk::ImuBatch b;
    b.time_mode = lk::ImuTimeMode::Absolute;
    b.sample_period_ns = static_cast<std::uint32_t>(std::clamp<std::int64_t>(imu.periodNs, 0, 0xFFFFFFFFLL));
    for (std::size_t j = k; j < std::min(k + 10, imu.samples.size()); ++j) {
      const ImuLog::Sample& s = imu.samples[j];
      b.samples.push_back({s.t_ns, s.dtheta, s.dvel, s.status});
    }
    outs.push_back({b.samples.back().tov_ns, 0, imuEnc.encode(b)});
  }
  std::uint32_t counter = 0;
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
    outs.push_back({starKey(f.t_ns), 1, starEnc.encode(sl)});
  }
  for (const LogAttitude& a : stars.attitudes) {
    lk::StarAttitude sa;
    sa.frame_counter = counter++;
    sa.exposure_mid_ns = a.t_ns;
    sa.frame = a.frame;
    sa.stars_used = a.stars;
    sa.q_c_s = a.q_c_s;
    sa.cov = {a.cov(0, 0), a.cov(0, 1), a.cov(0, 2), a.cov(1, 1), a.cov(1, 2), a.cov(2, 2)};
    outs.push_back({starKey(a.t_ns), 1, starEnc.encode(sa)});
  }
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
  std::stable_sort(outs.begin(), outs.end(),
                   [](const Out& a, const Out& b) { return a.key != b.key ? a.key < b.key : a.order < b.order; });

  ImportedSession s;
  const LiveOptions lo = LivePipeline::optionsFor(sc);
  s.header = LivePipeline::header(sc, lo, "import:" + opt.imuFile);
  // Records: up to 16 frames each, receipt time = the frame's time from the first one (monotonic).
  const std::int64_t key0 = outs.empty() ? 0 : outs.front().key;
  std::int64_t rx = 0;
  Record cur;
  int inCur = 0;
  for (const Out& o : outs) {
    rx = std::max(rx, o.key - key0);
    if (inCur == 0) cur = Record{RecordKind::Stream, rx, {}};
    cur.bytes.insert(cur.bytes.end(), o.bytes.begin(), o.bytes.end());
    if (++inCur == 16) {
      s.records.push_back(std::move(cur));
      inCur = 0;
    }
  }
  if (inCur) s.records.push_back(std::move(cur));
  s.records.push_back(Record{RecordKind::EndOfStream, rx, {}});

  ImportSummary& m = s.summary;
  m.imuSamples = imu.samples.size();
  m.imuFormat = imu.format;
  m.imuLayout = imu.layout;
  m.imuRates = imu.rates;
  m.imuPeriodS = static_cast<double>(imu.periodNs) * 1e-9;
  m.imuAxes = imu.axes;
  m.starFrames = stars.frames.size();
  m.attitudes = stars.attitudes.size();
  m.stars = stars.stars;
  m.spots = stars.spots;
  m.starLayout = stars.layout;
  m.starAxes = stars.axes;
  m.clockPairs = clock.pairs.size();
  m.clockLayout = clock.layout;
  m.frames = outs.size();
  m.durationS = static_cast<double>(imu.samples.back().t_ns - imu.samples.front().t_ns) * 1e-9;
  s.header["import"] = m.toJson();
  s.header["import"]["files"] = {{"imu", opt.imuFile}, {"stars", opt.starFile}, {"sync", opt.syncFile}};
  return s;
}

ImportSummary importLogsToRecording(const ImportOptions& opt, const Scenario& sc, const std::string& out) {
  ImportedSession s = importLogs(opt, sc);
  RecordingWriter w(out, s.header);
  for (const Record& r : s.records) w.append(r.kind, r.rx_ns, r.bytes.data(), r.bytes.size());
  w.flush();
  return s.summary;
}

}  // namespace starcal::live
