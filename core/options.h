// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file options.h
/// Options declared once. Each field of an options struct is declared in one table with its
/// JSON key (a dotted path: "site.lon_deg"), its unit (the JSON unit and the factor to the
/// member's unit), its range, its one-line description and how it is written; loading
/// (fromJson), validation, toJson and the printed listing all walk that table, so a key, unit or
/// range lives in exactly one place. The defaults are the struct's own (a default object, or a
/// preset, given to the Schema): the listing reads them from there.
///
/// Messages: a wrong type names where.key and the value given ("scenario.imu.rate_hz: expected
/// a number, got string \"x\"", jsonu), a value out of range names the key and the range
/// ("scenario.imu.rate_hz: expected 1 to 10000 Hz"), an unknown key lists the declared ones.
///
/// Kinds: double (with unit), integers (int, size_t, uint64, int64, range-checked on reading so
/// nothing wraps), bool, string, enum (name table), Vec3 (a number or 3 numbers, with unit),
/// pairs of doubles (a number or [a, b]), std::optional of double, bool or Vec3 (absent key =
/// unset), nested objects through the dotted path, and custom fields (reader and writer given).
/// Plain C++ (Eigen, nlohmann-json): no I/O; print() returns the text.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "error.h"
#include "json_util.h"

namespace starcal::opt {

using nlohmann::json;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The JSON unit of a field and its conversion: member = json / div * scale, and
/// json = member * out (when out != 0) or div * member / scale. The two forms reproduce the
/// arithmetic of the hand-written readers bit for bit (a recording replays exactly).
struct Unit {
  const char* name = "";
  double scale = 1.0;
  double div = 1.0;
  double out = 0.0;
};

/// Accepted values in JSON units; open ends exclude the bound. Infinite bounds mean none (a
/// number must still be finite).
struct Range {
  double lo = -kInf, hi = kInf;
  bool loOpen = false, hiOpen = false;
};
inline Range closed(double lo, double hi) { return {lo, hi, false, false}; }
inline Range openLo(double lo, double hi) { return {lo, hi, true, false}; }  ///< (lo, hi]
inline Range openHi(double lo, double hi) { return {lo, hi, false, true}; }  ///< [lo, hi)
inline Range open(double lo, double hi) { return {lo, hi, true, true}; }
inline Range atLeast(double lo) { return {lo, kInf, false, false}; }
inline Range below(double hi) { return {-kInf, hi, false, true}; }  ///< (-inf, hi)

enum class Kind { Number, Integer, Bool, String, Enum, Vec3, Pair, Custom };
inline const char* kindName(Kind k) {
  switch (k) {
    case Kind::Number: return "number";
    case Kind::Integer: return "integer";
    case Kind::Bool: return "bool";
    case Kind::String: return "string";
    case Kind::Enum: return "enum";
    case Kind::Vec3: return "vec3";
    case Kind::Pair: return "pair";
    case Kind::Custom: return "object";
  }
  return "?";
}

inline std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
/// "1 to 10000", "(0, 10]", "[0.01, 60)", ">= 0", "< 30".
inline std::string rangeText(const Range& r) {
  const bool lo = std::isfinite(r.lo), hi = std::isfinite(r.hi);
  if (lo && hi) {
    if (!r.loOpen && !r.hiOpen) return num(r.lo) + " to " + num(r.hi);
    return std::string(r.loOpen ? "(" : "[") + num(r.lo) + ", " + num(r.hi) + (r.hiOpen ? ")" : "]");
  }
  if (lo) return std::string(r.loOpen ? "> " : ">= ") + num(r.lo);
  if (hi) return std::string(r.hiOpen ? "< " : "<= ") + num(r.hi);
  return "any";
}

template <class S>
struct Field {
  std::string key;  ///< dotted path below the object ("site.lon_deg")
  Kind kind = Kind::Number;
  Unit unit;
  Range range;
  std::string help;
  bool optional = false;
  std::vector<std::string> names;  ///< Enum: the accepted names
  /// The "expected ..." text of a range error; generated from range and unit when empty.
  std::string expected;
  /// The text for values below the range (Vec3: "non-negative values"); expected when empty.
  std::string expectedLow;

  /// Reads the (present, non-null) value obj[leaf]; path = where of obj; self = this field.
  std::function<void(S&, const json& obj, const std::string& leaf, const std::string& path, const Field& self)> read;
  /// The JSON value; std::nullopt: not written.
  std::function<std::optional<json>(const S&)> write;
  /// Range check in the member's units: 0 in range, -1 below (or not finite), +1 above.
  std::function<int(const S&)> check;
  /// Further checks (other fields, special values): "" or the whole reason.
  std::function<std::string(const S&)> extra;
  /// Equality of this field in two objects (doubles: to a few ulp, the unit conversion rounds).
  std::function<bool(const S&, const S&)> same;
  /// Test values: a valid JSON value unlike the default (std::nullopt: generated), and bad ones.
  std::optional<json> sample;
  std::vector<json> bad;

  Field& why(std::string t) {
    expected = std::move(t);
    return *this;
  }
  Field& whyLow(std::string t) {
    expectedLow = std::move(t);
    return *this;
  }
  Field& also(std::function<std::string(const S&)> f) {
    extra = std::move(f);
    return *this;
  }
  Field& writtenIf(std::function<bool(const S&)> p) {
    auto w = write;
    write = [w, p](const S& s) -> std::optional<json> {
      if (!p(s)) return std::nullopt;
      return w(s);
    };
    return *this;
  }
  Field& testValue(json v) {
    sample = std::move(v);
    return *this;
  }
  Field& testBad(std::vector<json> v) {
    bad = std::move(v);
    return *this;
  }
  std::string expectedText() const {
    if (!expected.empty()) return expected;
    std::string t = rangeText(range);
    if (unit.name[0]) t += std::string(" ") + unit.name;
    return t;
  }
  std::string lowText() const { return expectedLow.empty() ? expectedText() : expectedLow; }
};

namespace detail {
inline bool near(double a, double b) {
  if (a == b) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::abs(a - b) <= 4 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
}
inline bool inRange(double v, double lo, double hi, const Range& r) {
  if (!std::isfinite(v)) return false;
  if (std::isfinite(r.lo) && (r.loOpen ? !(v > lo) : !(v >= lo))) return false;
  if (std::isfinite(r.hi) && (r.hiOpen ? !(v < hi) : !(v <= hi))) return false;
  return true;
}
/// 0: in range, -1: below (or not finite), +1: above.
inline int side(double v, double lo, double hi, const Range& r) {
  if (!std::isfinite(v)) return -1;
  if (std::isfinite(r.lo) && (r.loOpen ? !(v > lo) : !(v >= lo))) return -1;
  if (std::isfinite(r.hi) && (r.hiOpen ? !(v < hi) : !(v <= hi))) return 1;
  return 0;
}
}  // namespace detail

/// The declaration of one options struct S: fields in order, then fromJson, validate, toJson
/// and print from it.
template <class S>
class Schema {
 public:
  template <class T>
  using Ref = std::function<T&(S&)>;

  /// base(): the object fields take when their key is absent (the defaults; for the listing).
  explicit Schema(std::function<S()> base = [] { return S{}; }) : base_(std::move(base)) {}

  const std::vector<Field<S>>& fields() const { return fields_; }
  S base() const { return base_(); }

  /// Keys accepted in an object but read by the caller (the plan, the schema version).
  /// Listed in unknown-key messages where declared (between the fields declared before and after).
  void extraKey(const std::string& key) { extra_.push_back({key, fields_.size()}); }

  // ---- declarations ----

  /// A double in unit u; optional: std::optional<double> (absent = unset; nullWhenUnset: toJson
  /// writes null for unset, else leaves the key out). Integral members (ns from ms) round.
  template <class T>
  Field<S>& number(std::string key, Ref<T> get, Unit u, Range r, std::string help) {
    static_assert(std::is_arithmetic_v<T>);
    Field<S>& f = add(std::move(key), Kind::Number, u, r, std::move(help));
    f.read = [get, u, r](S& s, const json& o, const std::string& leaf, const std::string& path, const Field<S>&) {
      const double x = jsonu::number(o, leaf.c_str(), path);
      if constexpr (std::is_integral_v<T>) {
        // Clamped beyond the range first (so the conversion cannot overflow), then refused by validate.
        const double span = std::isfinite(r.hi - r.lo) ? r.hi - r.lo : 1.0;
        const double c = std::clamp(x, r.lo - span * 1e-9 - 1.0, r.hi + span * 1e-9 + 1.0);
        get(s) = static_cast<T>(std::llround(c / u.div * u.scale));
      } else {
        get(s) = x / u.div * u.scale;
      }
    };
    f.write = [get, u](const S& s) -> std::optional<json> { return json(toJsonUnit(get(const_cast<S&>(s)), u)); };
    f.check = [get, u, r](const S& s) -> int {
      const double v = static_cast<double>(get(const_cast<S&>(s)));
      const int sd = detail::side(v, r.lo / u.div * u.scale, r.hi / u.div * u.scale, r);
      return sd;
    };
    f.same = [get](const S& a, const S& b) {
      return detail::near(static_cast<double>(get(const_cast<S&>(a))), static_cast<double>(get(const_cast<S&>(b))));
    };
    return f;
  }
  Field<S>& number(std::string key, Ref<double> get, Unit u, Range r, std::string help) {
    return number<double>(std::move(key), std::move(get), u, r, std::move(help));
  }
  Field<S>& optNumber(std::string key, Ref<std::optional<double>> get, Unit u, Range r, std::string help,
                      bool nullWhenUnset = false) {
    Field<S>& f = add(std::move(key), Kind::Number, u, r, std::move(help));
    f.optional = true;
    f.read = [get, u](S& s, const json& o, const std::string& leaf, const std::string& path, const Field<S>&) {
      get(s) = jsonu::number(o, leaf.c_str(), path) / u.div * u.scale;
    };
    f.write = [get, u, nullWhenUnset](const S& s) -> std::optional<json> {
      const auto& v = get(const_cast<S&>(s));
      if (!v) return nullWhenUnset ? std::optional<json>(json(nullptr)) : std::nullopt;
      return json(toJsonUnit(*v, u));
    };
    f.check = [get, u, r](const S& s) -> int {
      const auto& v = get(const_cast<S&>(s));
      if (!v) return 0;
      const int sd = detail::side(*v, r.lo / u.div * u.scale, r.hi / u.div * u.scale, r);
      return sd;
    };
    f.same = [get](const S& a, const S& b) {
      const auto &x = get(const_cast<S&>(a)), &y = get(const_cast<S&>(b));
      return x.has_value() == y.has_value() && (!x || detail::near(*x, *y));
    };
    return f;
  }

  /// A non-negative integer, refused on reading outside [lo, hi] (nothing wraps).
  template <class T>
  Field<S>& integer(std::string key, Ref<T> get, Range r, const char* unitName, std::string help) {
    static_assert(std::is_integral_v<T>);
    Field<S>& f = add(std::move(key), Kind::Integer, Unit{unitName}, r, std::move(help));
    f.read = [get, r](S& s, const json& o, const std::string& leaf, const std::string& path, const Field<S>& self) {
      const std::uint64_t v = jsonu::uintOr(o, leaf.c_str(), path, 0);
      const double lo = std::max(r.lo, 0.0);
      const bool fits = static_cast<long double>(v) >= lo &&
                        (!std::isfinite(r.hi) || static_cast<long double>(v) <= static_cast<long double>(r.hi)) &&
                        v <= static_cast<std::uint64_t>(std::numeric_limits<T>::max());
      if (!fits) jsonu::fail(path + "." + leaf, self.expectedText(), &o.at(leaf));
      get(s) = static_cast<T>(v);
    };
    f.write = [get](const S& s) -> std::optional<json> { return json(get(const_cast<S&>(s))); };
    f.check = [get, r](const S& s) -> int {
      const long double v = static_cast<long double>(get(const_cast<S&>(s)));
      if (std::isfinite(r.lo) && v < static_cast<long double>(r.lo)) return -1;
      if (std::isfinite(r.hi) && v > static_cast<long double>(r.hi)) return 1;
      return 0;
    };
    f.same = [get](const S& a, const S& b) { return get(const_cast<S&>(a)) == get(const_cast<S&>(b)); };
    return f;
  }

  Field<S>& boolean(std::string key, Ref<bool> get, std::string help) {
    Field<S>& f = add(std::move(key), Kind::Bool, Unit{}, Range{}, std::move(help));
    f.read = [get](S& s, const json& o, const std::string& leaf, const std::string& path, const Field<S>&) {
      get(s) = jsonu::boolOr(o, leaf.c_str(), path, false);
    };
    f.write = [get](const S& s) -> std::optional<json> { return json(get(const_cast<S&>(s))); };
    f.same = [get](const S& a, const S& b) { return get(const_cast<S&>(a)) == get(const_cast<S&>(b)); };
    return f;
  }
  Field<S>& optBoolean(std::string key, Ref<std::optional<bool>> get, std::string help) {
    Field<S>& f = add(std::move(key), Kind::Bool, Unit{}, Range{}, std::move(help));
    f.optional = true;
    f.read = [get](S& s, const json& o, const std::string& leaf, const std::string& path, const Field<S>&) {
      get(s) = jsonu::boolOr(o, leaf.c_str(), path, false);
    };
    f.write = [get](const S& s) -> std::optional<json> {
      const auto& v = get(const_cast<S&>(s));
      if (!v) return std::nullopt;
      return json(*v);
    };
    f.same = [get](const S& a, const S& b) { return get(const_cast<S&>(a)) == get(const_cast<S&>(b)); };
    return f;
  }

  Field<S>& string(std::string key, Ref<std::string> get, std::string help) {
    Field<S>& f = add(std::move(key), Kind::String, Unit{}, Range{}, std::move(help));
    f.read = [get](S& s, const json& o, const std::string& leaf, const std::string& path, const Field<S>&) {
      get(s) = jsonu::string(o, leaf.c_str(), path);
    };
    f.write = [get](const S& s) -> std::optional<json> { return json(get(const_cast<S&>(s))); };
    f.same = [get](const S& a, const S& b) { return get(const_cast<S&>(a)) == get(const_cast<S&>(b)); };
    return f;
  }

  /// An enum with its names; a wrong name: "expected \"a\", \"b\" or \"c\"".
  template <class E>
  Field<S>& enumeration(std::string key, Ref<E> get, std::vector<std::pair<E, const char*>> table, std::string help) {
    Field<S>& f = add(std::move(key), Kind::Enum, Unit{}, Range{}, std::move(help));
    for (const auto& e : table) f.names.push_back(e.second);
    std::string list;
    for (std::size_t k = 0; k < table.size(); ++k)
      list += std::string(k == 0 ? "" : k + 1 == table.size() ? " or " : ", ") + "\"" + table[k].second + "\"";
    f.expected = list;
    f.read = [get, table, list](S& s, const json& o, const std::string& leaf, const std::string& path,
                                const Field<S>&) {
      const std::string v = jsonu::string(o, leaf.c_str(), path);
      for (const auto& e : table)
        if (v == e.second) {
          get(s) = e.first;
          return;
        }
      jsonu::fail(path + "." + leaf, list, &o.at(leaf));
    };
    f.write = [get, table](const S& s) -> std::optional<json> {
      for (const auto& e : table)
        if (get(const_cast<S&>(s)) == e.first) return json(e.second);
      return json("?");
    };
    f.same = [get](const S& a, const S& b) { return get(const_cast<S&>(a)) == get(const_cast<S&>(b)); };
    return f;
  }

  /// A Vec3: JSON a number (all three axes) or [x, y, z], in unit u.
  Field<S>& vec3(std::string key, Ref<Eigen::Vector3d> get, Unit u, Range r, std::string help) {
    return vec3Impl<false>(
        std::move(key), [get](S& s) -> Eigen::Vector3d* { return &get(s); }, nullptr, u, r, std::move(help));
  }
  Field<S>& optVec3(std::string key, Ref<std::optional<Eigen::Vector3d>> get, Unit u, Range r, std::string help) {
    return vec3Impl<true>(
        std::move(key), [get](S& s) -> Eigen::Vector3d* { return get(s) ? &*get(s) : nullptr; },
        [get](S& s) -> Eigen::Vector3d& {
          get(s) = Eigen::Vector3d::Zero();
          return *get(s);
        },
        u, r, std::move(help));
  }

  /// Two doubles: JSON a number (both) or [a, b] (shape: the text of a wrong shape).
  Field<S>& pair(std::string key, Ref<double> a, Ref<double> b, Unit u, Range r, std::string shape, std::string help,
                 bool numberForm = true) {
    Field<S>& f = add(std::move(key), Kind::Pair, u, r, std::move(help));
    f.read = [a, b, u, shape = std::move(shape), numberForm](S& s, const json& o, const std::string& leaf,
                                                             const std::string& path, const Field<S>&) {
      const json& v = o.at(leaf);
      if (numberForm && v.is_number()) {
        a(s) = b(s) = jsonu::number(o, leaf.c_str(), path) / u.div * u.scale;
      } else if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number()) {
        a(s) = v[0].get<double>() / u.div * u.scale;
        b(s) = v[1].get<double>() / u.div * u.scale;
      } else {
        jsonu::fail(path + "." + leaf, shape, &v);
      }
    };
    f.write = [a, b, u](const S& s) -> std::optional<json> {
      return json::array({toJsonUnit(a(const_cast<S&>(s)), u), toJsonUnit(b(const_cast<S&>(s)), u)});
    };
    f.check = [a, b, u, r](const S& s) -> int {
      const double lo = r.lo / u.div * u.scale, hi = r.hi / u.div * u.scale;
      const int sa = detail::side(a(const_cast<S&>(s)), lo, hi, r), sb = detail::side(b(const_cast<S&>(s)), lo, hi, r);
      if (sa < 0 || sb < 0) return -1;
      return sa > 0 || sb > 0 ? 1 : 0;
    };
    f.same = [a, b](const S& x, const S& y) {
      return detail::near(a(const_cast<S&>(x)), a(const_cast<S&>(y))) &&
             detail::near(b(const_cast<S&>(x)), b(const_cast<S&>(y)));
    };
    return f;
  }

  /// Anything else: reader, writer and equality given (the test values too).
  Field<S>& custom(std::string key, Kind kind, std::string help,
                   std::function<void(S&, const json&, const std::string&, const std::string&, const Field<S>&)> read,
                   std::function<std::optional<json>(const S&)> write, std::function<bool(const S&, const S&)> same) {
    Field<S>& f = add(std::move(key), kind, Unit{}, Range{}, std::move(help));
    f.read = std::move(read);
    f.write = std::move(write);
    f.same = std::move(same);
    return f;
  }

  // ---- use ----

  /// Reads every declared key present in j into s (absent keys leave s as it is). Unknown keys,
  /// wrong types and integers out of range are InputErrors naming where.key.
  void read(S& s, const json& j, const std::string& where) const {
    jsonu::object(j, where);
    checkKeys(j, "", where);
    for (const auto& f : fields_) {
      const json* o = &j;
      std::string path = where, leaf = f.key;
      bool present = true;
      for (auto dot = leaf.find('.'); dot != std::string::npos; dot = leaf.find('.')) {
        const std::string part = leaf.substr(0, dot);
        if (!jsonu::has(*o, part.c_str())) {
          present = false;
          break;
        }
        o = &o->at(part);
        path += "." + part;
        leaf = leaf.substr(dot + 1);
      }
      if (present && jsonu::has(*o, leaf.c_str())) f.read(s, *o, leaf, path, f);
    }
  }

  /// The first value out of range: InputError "where.key: why".
  void validate(const S& s, const std::string& where) const {
    for (const auto& f : fields_) {
      if (f.check) {
        const int sd = f.check(s);
        if (sd != 0) throw InputError(where + "." + f.key + ": expected " + (sd < 0 ? f.lowText() : f.expectedText()));
      }
      if (f.extra) {
        const std::string w = f.extra(s);
        if (!w.empty()) throw InputError(where + "." + f.key + ": " + w);
      }
    }
  }

  /// Every field toJson writes for s, in nested objects.
  json write(const S& s) const {
    json j = json::object();
    for (const auto& f : fields_) {
      const std::optional<json> v = f.write(s);
      if (!v) continue;
      json* o = &j;
      std::string leaf = f.key;
      for (auto dot = leaf.find('.'); dot != std::string::npos; dot = leaf.find('.')) {
        o = &(*o)[leaf.substr(0, dot)];
        leaf = leaf.substr(dot + 1);
      }
      (*o)[leaf] = *v;
    }
    return j;
  }

  /// One line per field: key, unit, range, default, the value in s, and the description.
  std::string print(const S& s, const std::string& where) const {
    const S d = base();
    std::vector<std::array<std::string, 6>> rows;
    rows.push_back({"key", "unit", "range", "default", "value", "description"});
    for (const auto& f : fields_) {
      std::string range;
      if (f.kind == Kind::Enum) {
        for (const auto& n : f.names) range += (range.empty() ? "" : "|") + n;
      } else if (f.kind == Kind::Number || f.kind == Kind::Integer || f.kind == Kind::Vec3 || f.kind == Kind::Pair) {
        range = rangeText(f.range);
      } else if (f.kind == Kind::Bool) {
        range = "true|false";
      }
      rows.push_back({where + "." + f.key, f.unit.name[0] ? f.unit.name : "-", range.empty() ? "-" : range,
                      valueText(f, d), valueText(f, s), f.help});
    }
    std::array<std::size_t, 5> w{};
    for (const auto& r : rows)
      for (std::size_t c = 0; c < 5; ++c) w[c] = std::max(w[c], r[c].size());
    std::string out;
    for (const auto& r : rows) {
      for (std::size_t c = 0; c < 5; ++c) out += r[c] + std::string(w[c] - r[c].size() + 2, ' ');
      out += r[5] + "\n";
    }
    return out;
  }

 private:
  // key and help are moved into the field (clang-tidy 14 sees the template's uses as copies).
  Field<S>& add(std::string key, Kind k, Unit u, Range r,  // NOLINT(performance-unnecessary-value-param)
                std::string help) {                        // NOLINT(performance-unnecessary-value-param)
    Field<S> f;
    f.key = std::move(key);
    f.kind = k;
    f.unit = u;
    f.range = r;
    f.help = std::move(help);
    fields_.push_back(std::move(f));
    return fields_.back();
  }

  static double toJsonUnit(double v, const Unit& u) { return u.out != 0.0 ? v * u.out : u.div * v / u.scale; }
  template <class T>
  static double toJsonUnit(T v, const Unit& u) {
    return toJsonUnit(static_cast<double>(v), u);
  }

  template <bool Opt>
  Field<S>& vec3Impl(std::string key, std::function<Eigen::Vector3d*(S&)> get, std::function<Eigen::Vector3d&(S&)> make,
                     Unit u, Range r, std::string help) {
    Field<S>& f = add(std::move(key), Kind::Vec3, u, r, std::move(help));
    f.optional = Opt;
    f.read = [get, make, u](S& s, const json& o, const std::string& leaf, const std::string& path, const Field<S>&) {
      const std::array<double, 3> a = jsonu::vec3(o, leaf.c_str(), path);
      Eigen::Vector3d& v = Opt ? make(s) : *get(s);
      v = Eigen::Vector3d(a[0], a[1], a[2]) / u.div * u.scale;
    };
    f.write = [get, u](const S& s) -> std::optional<json> {
      const Eigen::Vector3d* v = get(const_cast<S&>(s));
      if (!v) return std::nullopt;
      return json::array({toJsonUnit(v->x(), u), toJsonUnit(v->y(), u), toJsonUnit(v->z(), u)});
    };
    f.check = [get, u, r](const S& s) -> int {
      const Eigen::Vector3d* v = get(const_cast<S&>(s));
      if (!v) return 0;
      const double lo = r.lo / u.div * u.scale, hi = r.hi / u.div * u.scale;
      int worst = 0;
      for (int k = 0; k < 3; ++k) {
        const int sd = detail::side((*v)[k], lo, hi, r);
        if (sd < 0) return -1;
        worst = std::max(worst, sd);
      }
      return worst;
    };
    f.same = [get](const S& a, const S& b) {
      const Eigen::Vector3d *x = get(const_cast<S&>(a)), *y = get(const_cast<S&>(b));
      if (!x || !y) return !x && !y;
      for (int k = 0; k < 3; ++k)
        if (!detail::near((*x)[k], (*y)[k])) return false;
      return true;
    };
    return f;
  }

  /// Each object on the way to a field must be an object with only declared keys.
  void checkKeys(const json& o, const std::string& prefix, const std::string& path) const {
    std::vector<std::string> keys;
    std::set<std::string> nested;
    auto addKey = [&](const std::string& full) {
      if (full.compare(0, prefix.size(), prefix) != 0) return;
      const std::string rest = full.substr(prefix.size());
      const auto dot = rest.find('.');
      const std::string k = rest.substr(0, dot);
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
      if (dot != std::string::npos) nested.insert(k);
    };
    for (std::size_t i = 0; i <= fields_.size(); ++i) {
      if (prefix.empty())
        for (const auto& e : extra_)
          if (e.second == i) addKey(e.first);
      if (i < fields_.size()) addKey(fields_[i].key);
    }
    jsonu::onlyKeys(o, keys, path);
    for (const auto& k : keys)
      if (nested.count(k) && jsonu::has(o, k.c_str())) {
        const json& c = jsonu::object(o.at(k), path + "." + k);
        checkKeys(c, prefix + k + ".", path + "." + k);
      }
  }

  std::string valueText(const Field<S>& f, const S& s) const {
    const std::optional<json> v = f.write(s);
    if (!v || v->is_null()) return f.optional ? "unset" : "-";
    std::string t = v->is_number_float() ? num(v->template get<double>()) : v->dump();
    if (v->is_array()) {
      t = "[";
      for (std::size_t k = 0; k < v->size(); ++k)
        t += (k ? ", " : "") + ((*v)[k].is_number_float() ? num((*v)[k].template get<double>()) : (*v)[k].dump());
      t += "]";
    }
    return t.size() > 60 ? t.substr(0, 57) + "..." : t;
  }

  std::function<S()> base_;
  std::vector<Field<S>> fields_;
  std::vector<std::pair<std::string, std::size_t>> extra_;  // key, position among the fields
};

}  // namespace starcal::opt
