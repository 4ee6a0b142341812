// SPDX-License-Identifier: GPL-3.0-or-later
#include "noise/imu_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>

#include "error.h"
#include "link/link_decoder.h"
#include "receiver/recording.h"
#include "units.h"

namespace starcal::noise {

using nlohmann::json;
using namespace units;

const char* channelName(int c) {
  static const char* names[kChannels] = {"gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"};
  return c >= 0 && c < kChannels ? names[c] : "?";
}

TermUnit termUnit(Term t, bool gyro) {
  switch (t) {
    case Term::Quantization: return gyro ? TermUnit{"arcsec", "rad", 1.0 / kArcsec} : TermUnit{"mm/s", "m/s", 1e3};
    case Term::White:
      return gyro ? TermUnit{"deg/sqrt(h)", "rad/sqrt(s)", 1.0 / kDegPerSqrtHour}
                  : TermUnit{"ug/sqrt(Hz)", "m/s/sqrt(s)", 1.0 / kMicroGPerSqrtHz};
    case Term::BiasInstability:
      return gyro ? TermUnit{"deg/h", "rad/s", 1.0 / kDegPerHour} : TermUnit{"ug", "m/s^2", 1.0 / kMicroG};
    case Term::RateRandomWalk:
      return gyro ? TermUnit{"deg/h/sqrt(h)", "rad/s/sqrt(s)", 60.0 / kDegPerHour}
                  : TermUnit{"ug/sqrt(h)", "m/s^2/sqrt(s)", 60.0 / kMicroG};
    case Term::RateRamp:
      return gyro ? TermUnit{"deg/h/h", "rad/s^2", 3600.0 / kDegPerHour} : TermUnit{"ug/h", "m/s^3", 3600.0 / kMicroG};
  }
  return {};
}

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string g4(double v) { return fmt("%.4g", v); }

/// A sample buffered before the period and the offsets are known.
struct Held {
  std::int64_t t;
  double v[kChannels];
};

/// 1-s window statistics (for the not-static and vibration warnings).
struct Window {
  double t = 0.0;  // s since the first sample, start of the window
  bool afterBreak = false;
  double mean[kChannels] = {};  // per-sample increment minus the offset
  double sd[kChannels] = {};
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

struct NoiseAnalyzer::Impl {
  NoiseOptions opt;
  std::uint64_t maxSamples = 0;
  bool rates = false;
  static constexpr std::size_t kHold = 2000;
  std::vector<Held> held;
  bool started = false;
  std::int64_t periodNs = 0;
  double period = 0.0;
  std::vector<double> offset;
  std::unique_ptr<AllanAccumulator> acc;
  std::uint64_t samples = 0;
  std::int64_t t0 = 0, lastT = 0;
  std::uint64_t gaps = 0, missing = 0, jumps = 0;
  double longestGap = 0.0, firstGapT = -1.0, largestJump = 0.0, firstJumpT = -1.0;
  // windows
  std::int64_t W = 1;
  std::int64_t wn = 0;
  double ws[kChannels] = {}, wss[kChannels] = {};
  double wt = 0.0;
  bool wAfterBreak = false;
  std::vector<Window> windows;

  void start() {
    // The nominal period: the median of the first intervals; the offsets: the first samples' mean.
    std::vector<std::int64_t> d;
    for (std::size_t k = 1; k < held.size(); ++k)
      if (held[k].t > held[k - 1].t) d.push_back(held[k].t - held[k - 1].t);
    if (d.empty()) throw InputError("the IMU log's times do not advance");
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    periodNs = d[d.size() / 2];
    period = static_cast<double>(periodNs) * 1e-9;
    offset.assign(kChannels, 0.0);
    for (const Held& h : held)
      for (int c = 0; c < kChannels; ++c) offset[c] += h.v[c] * (rates ? period : 1.0);
    for (double& o : offset) o /= static_cast<double>(held.size());
    const std::int64_t maxM =
        std::max<std::int64_t>(1, static_cast<std::int64_t>(opt.maxTauFraction * static_cast<double>(maxSamples)));
    acc = std::make_unique<AllanAccumulator>(kChannels, tauGrid(maxM, opt.perDecade), offset);
    W = std::max<std::int64_t>(1, std::llround(1.0 / period));
    started = true;
    t0 = held.front().t;
    std::vector<Held> h;
    h.swap(held);
    bool first = true;
    for (const Held& s : h) {
      feed(s.t, s.v, first);
      first = false;
    }
  }

  void closeWindow() {
    if (wn >= std::max<std::int64_t>(1, W / 2)) {
      Window w;
      w.t = wt;
      w.afterBreak = wAfterBreak;
      const double n = static_cast<double>(wn);
      for (int c = 0; c < kChannels; ++c) {
        w.mean[c] = ws[c] / n;
        w.sd[c] = wn > 1 ? std::sqrt(std::max(0.0, (wss[c] - ws[c] * ws[c] / n) / (n - 1))) : 0.0;
      }
      windows.push_back(w);
      wAfterBreak = false;
    }
    wn = 0;
    std::fill(std::begin(ws), std::end(ws), 0.0);
    std::fill(std::begin(wss), std::end(wss), 0.0);
  }

  void breakHere() {
    acc->breakSeries();
    closeWindow();
    wAfterBreak = true;
  }

  void feed(std::int64_t t, const double* raw, bool first) {
    if (!first) {
      const std::int64_t dt = t - lastT;
      const double ts = static_cast<double>(t - t0) * 1e-9;
      if (2 * dt > 3 * periodNs) {
        ++gaps;
        const std::int64_t lost = std::llround(static_cast<double>(dt) / static_cast<double>(periodNs)) - 1;
        missing += static_cast<std::uint64_t>(std::max<std::int64_t>(0, lost));
        longestGap = std::max(longestGap, static_cast<double>(dt) * 1e-9);
        if (firstGapT < 0) firstGapT = ts;
        breakHere();
      } else if (2 * dt < periodNs) {
        ++jumps;
        largestJump = std::max(largestJump, std::abs(static_cast<double>(dt - periodNs)) * 1e-9);
        if (firstJumpT < 0) firstJumpT = ts;
        breakHere();
      }
    }
    lastT = t;
    double v[kChannels];
    for (int c = 0; c < kChannels; ++c) v[c] = raw[c] * (rates ? period : 1.0);
    acc->add(v);
    if (wn == 0) wt = static_cast<double>(t - t0) * 1e-9;
    for (int c = 0; c < kChannels; ++c) {
      const double x = v[c] - offset[c];
      ws[c] += x;
      wss[c] += x * x;
    }
    if (++wn >= W) closeWindow();
  }
};

NoiseAnalyzer::NoiseAnalyzer(std::uint64_t maxSamples, bool rates, const NoiseOptions& opt)
    : d_(std::make_unique<Impl>()) {
  d_->opt = opt;
  d_->maxSamples = std::max<std::uint64_t>(maxSamples, 1);
  d_->rates = rates;
  d_->held.reserve(Impl::kHold);
}

NoiseAnalyzer::~NoiseAnalyzer() = default;

std::uint64_t NoiseAnalyzer::samples() const { return d_->samples; }

void NoiseAnalyzer::add(std::int64_t t_ns, const Vec3& a, const Vec3& b) {
  Impl& d = *d_;
  ++d.samples;
  const double v[kChannels] = {a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
  if (!d.started) {
    Held h;
    h.t = t_ns;
    std::copy(v, v + kChannels, h.v);
    d.held.push_back(h);
    if (d.held.size() >= Impl::kHold) d.start();
    return;
  }
  d.feed(t_ns, v, false);
}

namespace {

/// The windows' first differences of channel c: steps above 10 robust sigma (and floor).
struct Steps {
  std::uint64_t count = 0;
  double firstT = -1.0, largest = 0.0, largestT = 0.0, sigma = 0.0;
  int largestChannel = 0;
};
Steps stepsOf(const std::vector<Window>& w, int c0, int c1, double floorPerSample) {
  Steps out;
  for (int c = c0; c < c1; ++c) {
    std::vector<double> d;
    for (std::size_t j = 1; j < w.size(); ++j)
      if (!w[j].afterBreak) d.push_back(w[j].mean[c] - w[j - 1].mean[c]);
    if (d.size() < 10) continue;
    const double med = median(d);
    std::vector<double> dev;
    dev.reserve(d.size());
    for (double x : d) dev.push_back(std::abs(x - med));
    const double sigma = 1.4826 * median(dev);
    const double lim = std::max(10.0 * sigma, floorPerSample);
    std::size_t k = 0;
    for (std::size_t j = 1; j < w.size(); ++j) {
      if (w[j].afterBreak) continue;
      const double x = d[k++];
      if (std::abs(x) > lim) {
        ++out.count;
        if (out.firstT < 0 || w[j].t < out.firstT) out.firstT = w[j].t;
        if (std::abs(x) > out.largest) {
          out.largest = std::abs(x);
          out.largestT = w[j].t;
          out.largestChannel = c;
          out.sigma = sigma;
        }
      }
    }
  }
  return out;
}

void staticWarnings(const std::vector<Window>& w, double period, std::int64_t W, NoiseReport& r) {
  // Rotation: a change of the gyros' 1-s mean rate above 10 robust sigma of such changes (and
  // above 0.001 deg/s); motion or tilt: the same of the specific force (and above 50 ug).
  const Steps g = stepsOf(w, 0, 3, 1e-3 * kDeg * period);
  const Steps a = stepsOf(w, 3, 6, 50.0 * kMicroG * period);
  if (g.count)
    r.warnings.push_back(
        {"not_static", "rotation seen: the 1-s mean rate of " + std::string(channelName(g.largestChannel)) +
                           " changed by " + g4(g.largest / period / kDeg) + " deg/s at t = " + fmt("%.0f", g.largestT) +
                           " s (10 sigma of such changes is " + g4(10 * g.sigma / period / kDeg) + " deg/s); " +
                           std::to_string(g.count) + " such changes, the first at t = " + fmt("%.0f", g.firstT) +
                           " s. The Allan deviation of a log that is not static is not the sensor's noise"});
  if (a.count)
    r.warnings.push_back({"not_static", "motion or tilt seen: the 1-s mean specific force of " +
                                            std::string(channelName(a.largestChannel)) + " changed by " +
                                            g4(a.largest / period / kMicroG) + " ug at t = " + fmt("%.0f", a.largestT) +
                                            " s (10 sigma of such changes is " + g4(10 * a.sigma / period / kMicroG) +
                                            " ug); " + std::to_string(a.count) +
                                            " such changes, the first at t = " + fmt("%.0f", a.firstT) + " s"});
  // Vibration: a window whose spread is 3x the median window's (needs 10 samples a window).
  if (W < 10) return;
  std::uint64_t count = 0;
  double worst = 0.0, worstT = 0.0, firstT = -1.0;
  int worstC = 0;
  for (int c = 0; c < kChannels; ++c) {
    std::vector<double> sd;
    for (const Window& x : w) sd.push_back(x.sd[c]);
    const double med = median(sd);
    if (!(med > 0)) continue;
    for (const Window& x : w)
      if (x.sd[c] > 3.0 * med) {
        ++count;
        if (firstT < 0 || x.t < firstT) firstT = x.t;
        if (x.sd[c] / med > worst) {
          worst = x.sd[c] / med;
          worstT = x.t;
          worstC = c;
        }
      }
  }
  if (count)
    r.warnings.push_back(
        {"vibration", "vibration or shocks seen: the sample spread of " + std::string(channelName(worstC)) +
                          " in the second at t = " + fmt("%.0f", worstT) + " s was " + fmt("%.1f", worst) +
                          "x its median; " + std::to_string(count) +
                          " such seconds (channels counted apart), the first at t = " + fmt("%.0f", firstT) + " s"});
}

void fitWarnings(NoiseReport& r) {
  // Too short for the bias instability: not seen, and the curve still falls with white noise (or
  // quantization) at its longest tau.
  for (int sensor = 0; sensor < 2; ++sensor) {
    std::string axes, bounds;
    double needH = 0.0;
    for (int c = 3 * sensor; c < 3 * sensor + 3; ++c) {
      const ChannelCurve& cc = r.channels[c].curve;
      const TermFit& bi = cc.fit.terms[static_cast<int>(Term::BiasInstability)];
      if (bi.seen || cc.points.empty()) continue;
      const Term last = cc.points.back().dominant;
      if (last != Term::White && last != Term::Quantization) continue;
      axes += (axes.empty() ? "" : ", ") + std::string(channelName(c));
      const TermUnit u = termUnit(Term::BiasInstability, sensor == 0);
      if (bi.bound > 0) {
        bounds += (bounds.empty() ? "" : ", ") + g4(bi.bound * u.perSi) + " " + u.display;
        // The white line meets a floor 0.664 B at tau* = (N / (0.664 B))^2; seeing the floor
        // takes taus of a few tau*, and the longest tau is a tenth of the log.
        const TermFit& w = cc.fit.terms[static_cast<int>(Term::White)];
        if (w.seen) {
          const double tauStar = std::pow(w.value / (0.664 * bi.bound), 2.0);
          needH = std::max(needH, 30.0 * tauStar / 3600.0);
        }
      }
    }
    if (axes.empty()) continue;
    std::string m = "the log (" + fmt("%.2f", r.durationS / 3600.0) + " h) is too short for the bias instability of " +
                    axes + ": their Allan deviation still falls as white noise at the longest tau (" + g4(r.maxTauS) +
                    " s, a tenth of the log)";
    if (!bounds.empty()) m += "; the bias instability is below " + bounds + " (95 %)";
    if (needH > 0) m += "; seeing a floor at that level takes a log of at least " + fmt("%.1f", needH) + " h";
    r.warnings.push_back({"too_short_bias_instability", m});
  }
}

}  // namespace

NoiseReport NoiseAnalyzer::finish() {
  Impl& d = *d_;
  if (d.samples < 20)
    throw InputError("the IMU log has " + std::to_string(d.samples) +
                     " samples: too few for an Allan analysis (at least 20)");
  if (!d.started) d.start();
  d.acc->flush();
  d.closeWindow();
  NoiseReport r;
  r.samples = d.samples;
  r.rates = d.rates;
  r.periodS = d.period;
  r.durationS = static_cast<double>(d.lastT - d.t0) * 1e-9;
  r.gaps = d.gaps;
  r.missingSamples = d.missing;
  r.clockJumps = d.jumps;
  r.pieces = d.acc->pieces();
  r.perDecade = d.opt.perDecade;
  const std::vector<std::uint64_t> pieces = d.acc->pieceLengths();
  // Taus up to a tenth of the samples received (the accumulator was sized from a bound).
  const auto maxM = static_cast<std::int64_t>(d.opt.maxTauFraction * static_cast<double>(d.samples));
  std::vector<std::int64_t> ms;
  std::vector<std::uint64_t> terms;
  for (std::size_t j = 0; j < d.acc->ms().size(); ++j)
    if (d.acc->ms()[j] <= std::max<std::int64_t>(1, maxM)) {
      ms.push_back(d.acc->ms()[j]);
      terms.push_back(d.acc->terms(j));
    }
  r.maxTauS = ms.empty() ? 0.0 : static_cast<double>(ms.back()) * d.period;
  for (int c = 0; c < kChannels; ++c) {
    std::vector<double> av;
    for (std::size_t j = 0; j < ms.size(); ++j) av.push_back(d.acc->avar(j, c, d.period));
    r.channels[c].name = channelName(c);
    r.channels[c].curve = fitCurve(ms, av, terms, pieces, d.period, d.opt.fit);
  }
  if (d.gaps)
    r.warnings.push_back({"gaps", std::to_string(d.gaps) + " gaps in the samples (" + std::to_string(d.missing) +
                                      " samples missing; the longest " + g4(d.longestGap) +
                                      " s, the first at t = " + fmt("%.1f", d.firstGapT) +
                                      " s): the log is analysed in pieces, no average spans a gap"});
  if (d.jumps)
    r.warnings.push_back(
        {"clock_jumps", std::to_string(d.jumps) + " clock jumps (a time less than half a period after the one " +
                            "before, or earlier; the largest off by " + g4(d.largestJump) + " s, the first at t = " +
                            fmt("%.1f", d.firstJumpT) + " s): the log is analysed in pieces"});
  staticWarnings(d.windows, d.period, d.W, r);
  fitWarnings(r);
  return r;
}

// ---------------------------------------------------------------------------------------------
// Front ends

namespace {
void progressEvery(const NoiseOptions& no, std::uint64_t done, std::uint64_t total, double& last) {
  if (!no.progress || total == 0) return;
  const double f = std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
  if (f - last >= 0.01) {
    last = f;
    no.progress(f);
  }
}
bool cancelled(const NoiseOptions& no) { return no.cancel && no.cancel->load(std::memory_order_relaxed); }
}  // namespace

NoiseReport analyzeImuLog(const std::string& path, const live::ImuLogOptions& opt, const NoiseOptions& no) {
  live::ImuLogStream st(path, opt, false);
  NoiseAnalyzer an(st.maxSamples(), st.info().rates, no);
  live::ImuLogStream::Sample s;
  double last = 0.0;
  bool stop = false;
  while (st.next(s)) {
    try {
      an.add(s.t_ns, s.a, s.b);
    } catch (const InputError& e) {  // the analyzer's own complaint (times that do not advance)
      throw InputError(path + ": " + e.what());
    }
    if ((an.samples() & 4095) == 0) {
      progressEvery(no, st.bytesRead(), st.fileSize(), last);
      if (cancelled(no)) {
        stop = true;
        break;
      }
    }
  }
  NoiseReport r;
  if (stop) {
    r.cancelled = true;
  } else {
    try {
      r = an.finish();
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  }
  r.file = path;
  r.source = "log";
  r.format = st.info().format;
  r.layout = st.info().layout;
  r.axes = st.info().axes;
  r.rates = st.info().rates;
  if (no.progress && !stop) no.progress(1.0);
  return r;
}

NoiseReport analyzeRecording(const std::string& path, const NoiseOptions& no) {
  live::RecordingReader rd(path);
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  // Every IMU sample takes at least one 60-byte record on the wire.
  NoiseAnalyzer an(ec ? 1000000 : size / link::kImuRecordSize + 1, false, no);
  link::FrameDecoder dec;
  int source = -1;
  std::uint64_t otherSources = 0, otherFrames = 0;
  dec.setCallback([&](const link::Frame& f) {
    const auto* b = std::get_if<link::ImuBatch>(&f.message);
    if (!b) return;
    if (source < 0) source = f.header.source_id;
    if (f.header.source_id != source) {
      ++otherFrames;
      otherSources |= 1ull << (f.header.source_id & 63);
      return;
    }
    try {
      for (const link::ImuSample& s : b->samples) an.add(s.tov_ns, s.dtheta_m, s.dvel_m);
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  });
  live::Record rec;
  std::uint64_t bytes = 0;
  double last = 0.0;
  bool stop = false;
  while (rd.next(rec)) {
    bytes += rec.bytes.size() + 20;
    if (rec.kind == live::RecordKind::Stream) {
      dec.feed(rec.bytes.data(), rec.bytes.size());
    } else if (rec.kind == live::RecordKind::Datagram) {
      dec.feed(rec.bytes.data(), rec.bytes.size());
      dec.finish();
    } else if (rec.kind == live::RecordKind::EndOfStream) {
      dec.finish();
    }
    progressEvery(no, bytes, size, last);
    if (cancelled(no)) {
      stop = true;
      break;
    }
  }
  dec.finish();
  NoiseReport r;
  if (stop) {
    r.cancelled = true;
  } else {
    if (an.samples() == 0) throw InputError(path + ": the recording has no IMU samples");
    try {
      r = an.finish();
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  }
  r.file = path;
  r.source = "recording";
  r.format = "recording";
  r.layout = "IMU_INCREMENTS of source " + std::to_string(std::max(source, 0));
  if (otherFrames)
    r.warnings.push_back({"imu_sources", std::to_string(otherFrames) +
                                             " IMU frames of other sources left out (only the first IMU source, " +
                                             std::to_string(source) + ", is analysed)"});
  if (!rd.corruptions().empty() || rd.truncated())
    r.warnings.push_back({"damaged", std::to_string(rd.corruptions().size()) + " damaged stretches skipped" +
                                         (rd.truncated() ? ", the file ends in a cut record" : "")});
  if (no.progress && !stop) no.progress(1.0);
  return r;
}

NoiseReport analyzeImuFile(const std::string& path, const live::ImuLogOptions& opt, const NoiseOptions& no) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("IMU log " + path + ": cannot open the file");
  char magic[8] = {};
  in.read(magic, 8);
  if (in.gcount() == 8 && std::memcmp(magic, "STARCALR", 8) == 0) return analyzeRecording(path, no);
  return analyzeImuLog(path, opt, no);
}

// ---------------------------------------------------------------------------------------------
// Output

json noiseJson(const NoiseReport& r) {
  json j;
  j["schema_version"] = 1;
  j["file"] = r.file;
  j["source"] = r.source;
  j["format"] = r.format;
  j["layout"] = r.layout;
  json ax = json::array();
  for (int i = 0; i < 3; ++i) ax.push_back({r.axes(i, 0), r.axes(i, 1), r.axes(i, 2)});
  j["axes"] = ax;
  j["rates"] = r.rates;
  j["cancelled"] = r.cancelled;
  j["samples"] = r.samples;
  j["period_s"] = r.periodS;
  j["duration_s"] = r.durationS;
  j["pieces"] = r.pieces;
  j["gaps"] = r.gaps;
  j["missing_samples"] = r.missingSamples;
  j["clock_jumps"] = r.clockJumps;
  j["tau_per_decade"] = r.perDecade;
  j["max_tau_s"] = r.maxTauS;
  json ch = json::object();
  for (int c = 0; c < kChannels; ++c) {
    const ChannelCurve& cc = r.channels[c].curve;
    const bool gyro = isGyro(c);
    json o;
    o["unit"] = gyro ? "rad/s" : "m/s^2";
    json pts = json::array();
    for (std::size_t i = 0; i < cc.points.size(); ++i) {
      const AllanPoint& p = cc.points[i];
      pts.push_back({{"tau_s", p.tau},
                     {"m", p.m},
                     {"adev", p.adev},
                     {"lo", p.lo},
                     {"hi", p.hi},
                     {"edf", p.edf},
                     {"terms", p.terms},
                     {"dominant", termKey(p.dominant)},
                     {"model", i < cc.fit.model.size() ? std::sqrt(cc.fit.model[i]) : 0.0}});
    }
    o["curve"] = pts;
    o["fit"] = {{"chi2", cc.fit.chi2}, {"dof", cc.fit.dof}, {"inflation", cc.fit.inflation}};
    json terms = json::object();
    for (const TermFit& t : cc.fit.terms) {
      const TermUnit u = termUnit(t.term, gyro);
      json tj;
      tj["seen"] = t.seen;
      tj["unit"] = u.display;
      tj["si_unit"] = u.si;
      if (t.seen) {
        tj["value"] = t.value * u.perSi;
        tj["sigma"] = t.sigma * u.perSi;
        tj["value_si"] = t.value;
        tj["sigma_si"] = t.sigma;
        tj["tau_range_s"] = {t.tauLo, t.tauHi};
        if (!gyro && t.term == Term::White) tj["value_m_s_sqrt_h"] = t.value * 60.0;
      } else {
        tj["why"] = t.why;
        tj["bound"] = t.bound > 0 ? json(t.bound * u.perSi) : json(nullptr);
        tj["bound_si"] = t.bound > 0 ? json(t.bound) : json(nullptr);
      }
      terms[termKey(t.term)] = tj;
    }
    o["terms"] = terms;
    ch[channelName(c)] = o;
  }
  j["channels"] = ch;
  json w = json::array();
  for (const NoiseWarning& x : r.warnings) w.push_back({{"code", x.code}, {"message", x.message}});
  j["warnings"] = w;
  return j;
}

std::string noiseTable(const NoiseReport& r) {
  std::string out;
  char b[512];
  std::snprintf(
      b, sizeof b, "IMU noise of %s (%s): %llu samples at %.4g ms, %.2f h, %llu piece%s, taus %.4g to %.4g s\n",
      r.file.c_str(), r.format.c_str(), static_cast<unsigned long long>(r.samples), r.periodS * 1e3,
      r.durationS / 3600.0, static_cast<unsigned long long>(r.pieces), r.pieces == 1 ? "" : "s", r.periodS, r.maxTauS);
  out += b;
  std::snprintf(b, sizeof b, "%-8s %-17s %-34s %-26s %s\n", "channel", "term", "value +- 1 sigma", "SI", "tau range");
  out += b;
  for (int c = 0; c < kChannels; ++c) {
    const bool gyro = isGyro(c);
    for (const TermFit& t : r.channels[c].curve.fit.terms) {
      const TermUnit u = termUnit(t.term, gyro);
      std::string val, si, range;
      if (t.seen) {
        val = g4(t.value * u.perSi) + " +- " + fmt("%.2g", t.sigma * u.perSi) + " " + u.display;
        si = g4(t.value) + " " + u.si;
        range = g4(t.tauLo) + " - " + g4(t.tauHi) + " s";
        if (!gyro && t.term == Term::White) range += "  (= " + g4(t.value * 60.0) + " m/s/sqrt(h))";
      } else {
        val = "not seen" + (t.bound > 0 ? " (< " + g4(t.bound * u.perSi) + " " + u.display + ")" : std::string());
        range = t.why;
      }
      std::snprintf(b, sizeof b, "%-8s %-17s %-34s %-26s %s\n", channelName(c), termKey(t.term), val.c_str(),
                    si.c_str(), range.c_str());
      out += b;
    }
  }
  if (r.warnings.empty()) {
    out += "warnings: none\n";
  } else {
    out += "warnings:\n";
    for (const NoiseWarning& w : r.warnings) out += "  " + w.code + ": " + w.message + "\n";
  }
  return out;
}

std::string noiseCsv(const NoiseReport& r) {
  std::string out = "channel,tau_s,m,adev,lo,hi,edf,terms,dominant,model_adev,unit\n";
  char b[320];
  for (int c = 0; c < kChannels; ++c) {
    const ChannelCurve& cc = r.channels[c].curve;
    for (std::size_t i = 0; i < cc.points.size(); ++i) {
      const AllanPoint& p = cc.points[i];
      std::snprintf(b, sizeof b, "%s,%.9g,%lld,%.9g,%.9g,%.9g,%.6g,%llu,%s,%.9g,%s\n", channelName(c), p.tau,
                    static_cast<long long>(p.m), p.adev, p.lo, p.hi, p.edf, static_cast<unsigned long long>(p.terms),
                    termKey(p.dominant), i < cc.fit.model.size() ? std::sqrt(cc.fit.model[i]) : 0.0,
                    isGyro(c) ? "rad/s" : "m/s^2");
      out += b;
    }
  }
  return out;
}

Scenario staticLogScenario(const Scenario& sc, double seconds, double rateHz) {
  Scenario s = sc;
  s.imu.rateHz = rateHz;
  s.star.rateHz = 0.01;
  Segment h;
  h.type = SegmentType::Hold;
  h.duration = seconds;
  s.plan.segments = {h};
  return s;
}

Scenario withFittedNoise(const Scenario& base, const NoiseReport& r, std::vector<std::string>* notes) {
  Scenario sc = base;
  struct Key {
    const char* name;
    Term term;
    int sensor;  // 0 gyro, 1 accel
    Vec3 ImuConfig::*field;
  };
  static const Key keys[] = {
      {"imu.arw_deg_sqrt_h", Term::White, 0, &ImuConfig::arw},
      {"imu.vrw_ug_sqrt_hz", Term::White, 1, &ImuConfig::vrw},
      {"imu.gyro_bias_instability_deg_h", Term::BiasInstability, 0, &ImuConfig::gyroBiasInstability},
      {"imu.accel_bias_instability_ug", Term::BiasInstability, 1, &ImuConfig::accelBiasInstability},
      {"imu.gyro_rrw_deg_h_sqrt_h", Term::RateRandomWalk, 0, &ImuConfig::gyroRrw},
      {"imu.accel_rrw_ug_sqrt_h", Term::RateRandomWalk, 1, &ImuConfig::accelRrw},
  };
  for (const Key& k : keys) {
    Vec3 v;
    std::string missing;
    for (int a = 0; a < 3; ++a) {
      const TermFit& t = r.channels[3 * k.sensor + a].curve.fit.terms[static_cast<int>(k.term)];
      if (t.seen)
        v[a] = t.value;
      else
        missing += (missing.empty() ? "" : ", ") + std::string(channelName(3 * k.sensor + a)) + " (" + t.why + ")";
    }
    const TermUnit u = termUnit(k.term, k.sensor == 0);
    if (!missing.empty()) {
      if (notes)
        notes->push_back(std::string(k.name) + " left as it was: " + termKey(k.term) + " not seen on " + missing);
      continue;
    }
    sc.imu.*k.field = v;
    if (notes)
      notes->push_back(std::string(k.name) + " = [" + g4(v.x() * u.perSi) + ", " + g4(v.y() * u.perSi) + ", " +
                       g4(v.z() * u.perSi) + "] " + u.display);
  }
  if (notes) {
    if (base.filter.arw)
      notes->push_back("filter.q.arw_deg_sqrt_h is set and the filter uses it instead of imu.arw_deg_sqrt_h");
    if (base.filter.vrw)
      notes->push_back("filter.q.vrw_ug_sqrt_hz is set and the filter uses it instead of imu.vrw_ug_sqrt_hz");
  }
  sc.validate();
  return sc;
}

}  // namespace starcal::noise
