// SPDX-License-Identifier: GPL-3.0-or-later
// Options declared once (issue 13, core/options.h): for Scenario and LiveOptions the tests walk
// the declaration itself, so a field added to it is covered without touching this file:
//  - every field set to a valid non-default value survives toJson -> fromJson;
//  - toJson writes only declared keys, and every declared key is written (in some scenario);
//  - a wrong type and a value beyond each end of every declared range give an InputError naming
//    the key;
//  - the printed listing names every key.
#include <QtTest>

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "error.h"
#include "options.h"
#include "receiver/live_options.h"
#include "scenario.h"

using namespace starcal;
using nlohmann::json;

namespace {

template <class S>
using FieldT = opt::Field<S>;

/// A valid JSON value for f, unlike its value in base: declared (testValue) or from the kind and range.
template <class S>
json sampleFor(const FieldT<S>& f, const S& base) {
  if (f.sample) return *f.sample;
  const std::optional<json> d = f.write(base);
  auto pick = [&](double frac) {
    const opt::Range& r = f.range;
    const bool lo = std::isfinite(r.lo), hi = std::isfinite(r.hi);
    double dv = 0.0;
    if (d && d->is_number()) dv = d->get<double>();
    if (d && d->is_array() && !d->empty() && (*d)[0].is_number()) dv = (*d)[0].get<double>();
    if (lo && hi) return r.lo + frac * (r.hi - r.lo);
    if (lo) return std::max(dv, r.lo) + 1.0 + frac;
    if (hi) return std::min(dv, r.hi) - 1.0 - frac;
    return dv + 1.0 + frac;
  };
  switch (f.kind) {
    case opt::Kind::Number: return pick(0.37);
    case opt::Kind::Integer: return static_cast<std::uint64_t>(std::llround(pick(0.37)));
    case opt::Kind::Vec3: return json::array({pick(0.37), pick(0.41), pick(0.43)});
    case opt::Kind::Pair: return json::array({pick(0.37), pick(0.41)});
    case opt::Kind::Bool: return !(d && d->is_boolean() && d->get<bool>());
    case opt::Kind::String: return "test-" + f.key;
    case opt::Kind::Enum: {
      const std::string cur = d && d->is_string() ? d->get<std::string>() : f.names.front();
      for (std::size_t k = 0; k < f.names.size(); ++k)
        if (f.names[k] == cur) return f.names[(k + 1) % f.names.size()];
      return f.names.front();
    }
    case opt::Kind::Custom: break;
  }
  return nullptr;  // a custom field needs a declared testValue
}

template <class S>
void setField(S& s, const FieldT<S>& f, const json& v) {
  const json o = {{"v", v}};
  f.read(s, o, "v", "test", f);
}

/// Wrong types and values beyond each finite end of the range (JSON units), plus declared ones.
template <class S>
std::vector<json> badFor(const FieldT<S>& f) {
  std::vector<json> out = f.bad;
  const opt::Range& r = f.range;
  const double span = std::isfinite(r.hi - r.lo) ? std::max(1.0, r.hi - r.lo) : 1.0;
  auto shaped = [&](double x) -> json {
    if (f.kind == opt::Kind::Integer) {
      if (x < 0) return static_cast<long long>(std::floor(x));
      return static_cast<std::uint64_t>(std::ceil(x));
    }
    if (f.kind == opt::Kind::Pair) return json::array({x, x});
    if (f.kind == opt::Kind::Vec3) return json::array({0.5 * (std::isfinite(r.lo) ? r.lo : 0.0), x, x});
    return x;
  };
  switch (f.kind) {
    case opt::Kind::Number:
    case opt::Kind::Integer:
    case opt::Kind::Vec3:
    case opt::Kind::Pair:
      if (std::isfinite(r.hi)) out.push_back(shaped(r.hi + span));
      if (std::isfinite(r.lo)) out.push_back(shaped(r.lo - span));
      out.push_back("x");
      out.push_back(json::array({1, 2, 3, 4, 5}));
      if (f.kind == opt::Kind::Integer) out.push_back(2.5);
      break;
    case opt::Kind::Bool: out.push_back("x"); break;
    case opt::Kind::Enum:
      out.push_back("no_such_name");
      out.push_back(5);
      break;
    case opt::Kind::String: out.push_back(5); break;
    case opt::Kind::Custom: break;
  }
  return out;
}

json* at(json& j, const std::string& key) {
  json* o = &j;
  std::string leaf = key;
  for (auto dot = leaf.find('.'); dot != std::string::npos; dot = leaf.find('.')) {
    o = &(*o)[leaf.substr(0, dot)];
    leaf = leaf.substr(dot + 1);
  }
  return &(*o)[leaf];
}

/// Keys of j: down objects until a declared key (or an extra one) is met.
void leaves(const json& j, const std::string& prefix, const std::set<std::string>& declared,
            std::set<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string k = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (!declared.count(k) && it->is_object())
      leaves(*it, k, declared, out);
    else
      out.insert(k);
  }
}

/// The whole check of one declared struct. fromJson(j) reads and validates.
template <class S>
void checkSchema(const opt::Schema<S>& schema, const std::function<S(const json&)>& fromJson,
                 const std::function<json(const S&)>& toJson, const std::function<void(const S&)>& validate,
                 const std::string& where, const std::set<std::string>& extras) {
  const S base = schema.base();
  const auto& fields = schema.fields();
  QVERIFY(!fields.empty());
  std::set<std::string> declared(extras);
  for (const auto& f : fields) QVERIFY2(declared.insert(f.key).second, ("declared twice: " + f.key).c_str());

  // Every field set to a non-default value.
  S all = base;
  for (const auto& f : fields) {
    const json v = sampleFor(f, base);
    QVERIFY2(!v.is_null(), ("no test value for " + f.key).c_str());
    setField(all, f, v);
    QVERIFY2(!f.same(all, base), ("the test value of " + f.key + " is its default").c_str());
  }
  // Passes: all fields changed, then each enum name in turn (keys written only in some modes).
  std::vector<S> passes{all};
  for (const auto& f : fields)
    if (f.kind == opt::Kind::Enum)
      for (const auto& n : f.names) {
        S p = all;
        setField(p, f, n);
        passes.push_back(p);
      }
  std::set<std::string> covered;
  std::map<std::string, json> contextOf;  // a JSON in which the key is written
  for (const S& p : passes) {
    try {
      validate(p);
    } catch (const InputError& e) {
      QFAIL((std::string("the test values do not validate: ") + e.what()).c_str());
    }
    const json j = toJson(p);
    std::set<std::string> keys;
    leaves(j, "", declared, keys);
    for (const auto& k : keys) QVERIFY2(declared.count(k), ("toJson writes an undeclared key: " + k).c_str());
    S back;
    try {
      back = fromJson(j);
    } catch (const InputError& e) {
      QFAIL((std::string("toJson -> fromJson: ") + e.what()).c_str());
    }
    for (const auto& f : fields) {
      if (!f.write(p)) continue;
      QVERIFY2(keys.count(f.key), ("written but not found: " + f.key).c_str());
      QVERIFY2(f.same(p, back), ("changed by toJson -> fromJson: " + where + "." + f.key).c_str());
      covered.insert(f.key);
      if (!contextOf.count(f.key)) contextOf[f.key] = j;
    }
  }
  for (const auto& f : fields) QVERIFY2(covered.count(f.key), ("never written by toJson: " + f.key).c_str());

  // Bad values: an InputError naming the key.
  int tried = 0;
  for (const auto& f : fields) {
    for (const json& b : badFor(f)) {
      json j = contextOf.at(f.key);
      *at(j, f.key) = b;
      std::string msg;
      try {
        fromJson(j);
      } catch (const InputError& e) {
        msg = e.what();
      }
      const std::string name = where + "." + f.key;
      QVERIFY2(msg.find(name) != std::string::npos,
               (name + " = " + b.dump() + ": expected an InputError naming it, got \"" + msg + "\"").c_str());
      ++tried;
    }
  }
  QVERIFY(tried >= static_cast<int>(fields.size()));
  qInfo("%s: %d fields, %d passes, %d bad values refused", where.c_str(), static_cast<int>(fields.size()),
        static_cast<int>(passes.size()), tried);

  // The listing names every key, with the current value.
  const std::string text = schema.print(all, where);
  for (const auto& f : fields)
    QVERIFY2(text.find(where + "." + f.key + " ") != std::string::npos, ("not in the listing: " + f.key).c_str());
}

}  // namespace

class TestOptions : public QObject {
  Q_OBJECT
 private slots:
  void liveOptions() {
    checkSchema<live::LiveOptions>(
        live::LiveOptions::schema(), [](const json& j) { return live::LiveOptions::fromJson(j); },
        [](const live::LiveOptions& o) { return o.toJson(); }, [](const live::LiveOptions& o) { o.validate(); },
        "live_options", {});
  }

  void scenario() {
    checkSchema<Scenario>(
        Scenario::schema(), [](const json& j) { return Scenario::fromJson(j); },
        [](const Scenario& s) { return s.toJson(); }, [](const Scenario& s) { s.validate(); }, "scenario",
        {"schema_version", "preset", "plan", "plan_file"});
  }

  void liveOptionsWireFormat() {
    // The keys and units of a recording header stay those of recordings written before.
    const json j = live::LiveOptions().toJson();
    QCOMPARE(j.size(), std::size_t(17));
    QCOMPARE(j.at("reorder_window_ms").get<double>(), 50.0);
    QVERIFY(j.at("star_noise_rad").is_null());
    QVERIFY(j.at("imu_clock_ppm").is_null());  // session 7; older headers lack it: unknown
    json older = j;
    older.erase("imu_clock_ppm");
    QVERIFY(!live::LiveOptions::fromJson(older).imuClockPpm);
    QCOMPARE(j.at("time_sync_window").get<int>(), 60);
    live::LiveOptions o;
    o.reorderWindowNs = 12'345'678;
    QCOMPARE(live::LiveOptions::fromJson(o.toJson()).reorderWindowNs, std::int64_t(12'345'678));
  }

  void listingShowsUnitsAndDefaults() {
    Scenario s = Scenario::preset("paper-group3");
    const std::string t = s.print();
    // scenario.imu.rate_hz  Hz  1 to 10000  100  100  IMU sample rate
    QVERIFY(t.find("scenario.imu.rate_hz") != std::string::npos);
    QVERIFY(t.find("deg/h") != std::string::npos);
    QVERIFY(t.find("synthetic|boresight|catalog") != std::string::npos);
    const auto line = t.substr(t.find("scenario.star_sensor.mode"));
    QVERIFY(line.substr(0, line.find('\n')).find("\"boresight\"") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestOptions)
#include "tst_options.moc"
