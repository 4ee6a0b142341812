// SPDX-License-Identifier: GPL-3.0-or-later
#include "logs/imu_compensate.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "error.h"
#include "json_util.h"
#include "output_file.h"

namespace starcal::live {

using nlohmann::json;

namespace {

/// The SI value of state `name` in summary["final"], or false when the summary has none.
bool finalValue(const json& fin, const std::string& name, const std::string& file, double& si) {
  if (!fin.is_object() || !fin.contains(name)) return false;
  const json& s = fin.at(name);
  if (!s.is_object() || !s.contains("estimate") || !s.at("estimate").is_number())
    throw InputError("calibration " + file + ": final." + name + ".estimate: expected a number, got " +
                     jsonu::brief(s.is_object() && s.contains("estimate") ? s.at("estimate") : s));
  const int id = globalStateIndex(name);
  si = s.at("estimate").get<double>() / kAllStates[static_cast<std::size_t>(id)].scale;
  if (!std::isfinite(si))
    throw InputError("calibration " + file + ": final." + name + ".estimate: expected a finite number");
  return true;
}

}  // namespace

ImuCalibration imuCalibrationFromSummary(const json& summary, const std::string& file) {
  if (!summary.is_object() || !summary.contains("final") || !summary.at("final").is_object())
    throw InputError("calibration " + file + ": expected a calibration summary JSON with \"final\" (run --json, " +
                     "calibrate --json), got " + jsonu::brief(summary));
  const json& fin = summary.at("final");
  ImuCalibration c;
  c.file = file;
  const StateLayout sm(model_term::kScaleMisalignment);
  for (int i = sm.kg(); i < sm.ka() + 6; ++i)
    if (!fin.contains(std::string(sm.name(i))))
      throw InputError("calibration " + file + ": no Kg/Ka: calibrate with model \"scale_misalignment\"");
  // Every IMU-model term the summary estimated (the optional ones only when it has them).
  const StateLayout all(model_term::kAll);
  forEachImuState(all, c.errors, [&](int i, double& v) {
    double si = 0.0;
    if (finalValue(fin, std::string(all.name(i)), file, si)) v = si;
  });
  for (int k = 0; k < 3; ++k) {
    const std::string e(kStateNames[kEps + k]), n(kStateNames[kNabla + k]);
    if (!finalValue(fin, e, file, c.eps[k]) || !finalValue(fin, n, file, c.nabla[k]))
      throw InputError("calibration " + file + ": final has no " + e + " or " + n + " estimate");
  }
  return c;
}

ImuCalibration readImuCalibration(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError("calibration " + path + ": no such file (expected a calibration summary JSON)");
  return imuCalibrationFromSummary(jsonu::readFile(path), path);
}

namespace {

/// Copies the raw lines of a log to the output and replaces the sample lines.
class LineCopier {
 public:
  LineCopier(const std::string& in, io::StreamFile& out) : in_(in, std::ios::binary), out_(out) {
    if (!in_) throw InputError("IMU log " + in + ": cannot open the file");
  }
  /// Copies the lines before line `no` (1-based), then writes text in place of line no.
  void replace(std::size_t no, const std::string& text) {
    while (n_ + 1 < no) copyOne();
    std::string raw;
    const bool eol = read(raw);
    // A UTF-8 byte order mark the reader skipped stays in front of the first line.
    const bool bom =
        n_ == 1 && raw.size() >= 3 && raw.compare(0, 3, "\xEF\xBB\xBF") == 0 && text.compare(0, 3, raw, 0, 3) != 0;
    put((bom ? raw.substr(0, 3) : std::string()) + text, eol);
  }
  /// Copies the rest of the log.
  void finish() {
    while (in_.peek() != std::char_traits<char>::eof()) copyOne();
  }
  std::uint64_t lines() const { return n_; }

 private:
  bool read(std::string& line) {
    std::getline(in_, line);
    ++n_;
    return !in_.eof();  // the line ended with '\n'
  }
  void copyOne() {
    std::string raw;
    const bool eol = read(raw);
    put(raw, eol);
  }
  void put(const std::string& s, bool eol) {
    out_.write(s.data(), s.size());
    if (eol) out_.write("\n", 1);
  }
  std::ifstream in_;
  io::StreamFile& out_;
  std::uint64_t n_ = 0;
};

}  // namespace

CompensateReport compensateImuLog(const std::string& in, const ImuLogOptions& opt, const ImuCalibration& cal,
                                  const std::string& out) {
  {
    std::error_code ec;
    if (std::filesystem::equivalent(in, out, ec))
      throw InputError("--out " + out + ": is the IMU log itself; write the compensated log to a new file");
  }
  ImuLogStream st(in, opt, true);
  const bool rates = st.info().rates;
  const ImuErrors& e = cal.errors;
  const bool optionalTerms = !e.Gs.isZero(0.0) || !e.leverY.isZero(0.0) || !e.leverZ.isZero(0.0) || e.skew != 0.0;
  io::StreamFile file(out, "compensated IMU log");
  CompensateReport rep;
  try {
    LineCopier copy(in, file);
    ImuCompensation comp(e);
    struct Pending {
      ImuLogStream::Sample s;
      std::string text;
    };
    auto write = [&](const Pending& p, double h) {
      Vec3 a, b;
      if (!rates) {
        comp.apply(p.s.a, p.s.b, h, cal.eps, cal.nabla, a, b);
      } else if (!optionalTerms) {
        comp.apply(p.s.a, p.s.b, 1.0, cal.eps, cal.nabla, a, b);  // the rate formula: h = 1 s
      } else {
        comp.apply(p.s.a * h, p.s.b * h, h, cal.eps, cal.nabla, a, b);  // the size effect needs the interval
        a /= h;
        b /= h;
      }
      copy.replace(p.s.line, st.withValues(p.text, a, b));
      ++rep.samples;
    };
    // Each sample's interval is its time minus the previous sample's; the first sample's, the second's.
    Pending prev, cur;
    bool havePrev = false, haveBefore = false;
    std::int64_t tBefore = 0;
    while (st.next(cur.s)) {
      cur.text = st.lineText();
      if (havePrev) {
        const std::int64_t dt = haveBefore ? prev.s.t_ns - tBefore : cur.s.t_ns - prev.s.t_ns;
        write(prev, static_cast<double>(dt) * 1e-9);
        tBefore = prev.s.t_ns;
        haveBefore = true;
      }
      std::swap(prev, cur);
      havePrev = true;
    }
    if (!haveBefore) throw InputError("IMU log " + in + ": fewer than 2 samples, nothing to compensate");
    write(prev, static_cast<double>(prev.s.t_ns - tBefore) * 1e-9);
    copy.finish();
    rep.lines = copy.lines();
  } catch (...) {
    file.removeCreated();
    throw;
  }
  if (!file.close() || file.failed()) {
    const std::string why = file.error();
    file.removeCreated();
    throw InputError(why);
  }
  rep.format = st.info().format;
  rep.layout = st.info().layout;
  rep.rates = rates;
  return rep;
}

}  // namespace starcal::live
