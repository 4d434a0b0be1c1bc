#pragma once
// One declaration of an options struct's user-facing fields: key, unit, range and doc. Reading
// from YAML, validation of values set in code, writing to JSON and the docs table all come from
// it, so the schema cannot drift between them (docs/ARCHITECTURE.md §4: a detector or sensor
// declares its options once, in its own file).
//
//   const OptionTable<WarningOptions>& Table() {
//     static const auto t = OptionTable<WarningOptions>()
//         .Number("near_max", &WarningOptions::near_max, "m", {0, 20, true}, "Upper bound of near")
//         .Rule([](const WarningOptions& o) { return Need(o.near_max < o.medium_max, "near_max <
//         medium_max"); });
//     return t;
//   }
//
// Angles are stored in radians and written by the user in degrees: their keys end in `_deg`
// and their ranges are stated in degrees (docs/ARCHITECTURE.md §2).

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"

namespace etasim {

/// A failed cross-field rule: its message, or nothing when the rule holds.
inline std::optional<std::string> Need(bool ok, std::string message) {
  return ok ? std::nullopt : std::optional<std::string>(std::move(message));
}
/// The same in the form of a range error: "key = value (allowed ...)".
inline std::optional<std::string> Need(bool ok, const std::string& key, double value,
                                       const std::string& allowed) {
  return Need(ok, key + " = " + FormatValue(value) + " (allowed " + allowed + ")");
}

template <class T>
class OptionTable {
 public:
  /// Accessor of one field of T (a member pointer, or a lambda for nested members).
  template <class V>
  using Access = std::function<V&(T&)>;

  struct Field {
    std::string key;   ///< as the user writes it
    std::string unit;  ///< "m", "deg", "px", "" ...
    std::string allowed;
    std::string doc;
    std::function<void(YamlMap&, T&)> read;
    std::function<std::optional<std::string>(const T&)> check;  ///< "key = v (allowed ...)"
    std::function<nlohmann::json(const T&)> write;
  };

  OptionTable& Number(std::string key, Access<double> f, std::string unit, Range r,
                      std::string doc) {
    return Scalar(std::move(key), std::move(f), std::move(unit), r, std::move(doc), 1.0);
  }
  /// An angle: stored in rad, `key` ends in `_deg`, `deg_range` in degrees.
  OptionTable& Angle(std::string key, Access<double> f, Range deg_range, std::string doc) {
    return Scalar(std::move(key), std::move(f), "deg", deg_range, std::move(doc),
                  std::numbers::pi / 180);
  }
  OptionTable& Integer(std::string key, Access<int> f, std::string unit, Range r, std::string doc) {
    Field fld{key, unit, DescribeRange(r), std::move(doc), {}, {}, {}};
    fld.read = [key, f, r](YamlMap& m, T& o) { f(o) = m.Integer(key, f(o), r); };
    fld.check = [key, f, r](const T& o) { return RangeProblem(key, f(const_cast<T&>(o)), r); };
    fld.write = [f](const T& o) { return nlohmann::json(f(const_cast<T&>(o))); };
    fields_.push_back(std::move(fld));
    return *this;
  }
  OptionTable& Bool(std::string key, Access<bool> f, std::string doc) {
    Field fld{key, "", "true, false", std::move(doc), {}, {}, {}};
    fld.read = [key, f](YamlMap& m, T& o) { f(o) = m.Bool(key, f(o)); };
    fld.check = [](const T&) { return std::optional<std::string>(); };
    fld.write = [f](const T& o) { return nlohmann::json(f(const_cast<T&>(o))); };
    fields_.push_back(std::move(fld));
    return *this;
  }
  /// A choice among named values of E (an enum or a string).
  template <class E>
  OptionTable& Choice(std::string key, Access<E> f, std::vector<std::pair<std::string, E>> names,
                      std::string doc) {
    std::string allowed;
    std::vector<std::string> keys;
    for (const auto& [n, v] : names) {
      allowed += (allowed.empty() ? "" : ", ") + n;
      keys.push_back(n);
    }
    auto name_of = [names](const E& v) {
      for (const auto& [n, e] : names)
        if (e == v) return n;
      return std::string("?");
    };
    Field fld{key, "", allowed, std::move(doc), {}, {}, {}};
    fld.read = [key, f, names, keys, name_of](YamlMap& m, T& o) {
      const std::string chosen = m.Choice(key, name_of(f(o)), keys);
      for (const auto& [n, e] : names)
        if (n == chosen) f(o) = e;
    };
    fld.check = [key, f, name_of, allowed](const T& o) {
      return Need(name_of(f(const_cast<T&>(o))) != "?", key + " is not one of " + allowed);
    };
    fld.write = [f, name_of](const T& o) { return nlohmann::json(name_of(f(const_cast<T&>(o)))); };
    fields_.push_back(std::move(fld));
    return *this;
  }
  /// A nested mapping `key:` read by its own table.
  template <class S>
  OptionTable& Section(std::string key, Access<S> f, const OptionTable<S>& sub, std::string doc) {
    Field fld{key, "", "a mapping", std::move(doc), {}, {}, {}};
    fld.read = [key, f, &sub](YamlMap& m, T& o) {
      YamlMap inner = m.Map(key);
      sub.Read(inner, f(o));
    };
    fld.check = [key, f, &sub](const T& o) -> std::optional<std::string> {
      try {
        sub.Validate(f(const_cast<T&>(o)));
      } catch (const std::invalid_argument& e) {
        return key + "." + e.what();
      }
      return std::nullopt;
    };
    fld.write = [f, &sub](const T& o) { return sub.Write(f(const_cast<T&>(o))); };
    fields_.push_back(std::move(fld));
    sections_.push_back({key, [&sub] { return sub.Markdown(); }});
    return *this;
  }
  /// A rule over several fields (an ordering, a dependency); checked after every field.
  OptionTable& Rule(std::function<std::optional<std::string>(const T&)> rule) {
    rules_.push_back(std::move(rule));
    return *this;
  }

  /// Reads every declared key of `m` into `o` (absent keys keep o's value), rejects keys the
  /// table does not declare, then checks the rules; errors are InputErrors at m's file:line.
  void Read(YamlMap& m, T& o) const {
    for (const auto& f : fields_) f.read(m, o);
    m.Finish();
    for (const auto& r : rules_)
      if (auto bad = r(o)) m.Fail("", *bad);
  }
  /// Checks values set in code: std::invalid_argument naming every bad field.
  void Validate(const T& o) const {
    std::string bad;
    for (const auto& f : fields_)
      if (auto b = f.check(o)) bad += (bad.empty() ? "" : "; ") + *b;
    for (const auto& r : rules_)
      if (auto b = r(o)) bad += (bad.empty() ? "" : "; ") + *b;
    if (!bad.empty()) throw std::invalid_argument(bad);
  }
  /// The values as a user would write them (angles in degrees).
  nlohmann::json Write(const T& o) const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& f : fields_) j[f.key] = f.write(o);
    return j;
  }
  /// A Markdown table of the options (key, default, unit, allowed, doc) for docs and --help.
  std::string Markdown(const T& defaults = T{}) const {
    std::ostringstream s;
    s << "| key | default | unit | allowed | meaning |\n|---|---|---|---|---|\n";
    const nlohmann::json d = Write(defaults);
    for (const auto& f : fields_) {
      if (d[f.key].is_object()) continue;
      const nlohmann::json& v = d[f.key];
      s << "| `" << f.key << "` | "
        << (v.is_number_float() ? FormatValue(v.get<double>()) : v.dump()) << " | " << f.unit
        << " | " << f.allowed << " | " << f.doc << " |\n";
    }
    for (const auto& [key, md] : sections_) s << "\n`" << key << "`:\n\n" << md();
    return s.str();
  }
  const std::vector<Field>& fields() const { return fields_; }

 private:
  OptionTable& Scalar(std::string key, Access<double> f, std::string unit, Range r, std::string doc,
                      double scale) {
    Field fld{key, unit, DescribeRange(r), std::move(doc), {}, {}, {}};
    fld.read = [key, f, r, scale](YamlMap& m, T& o) {
      f(o) = m.Number(key, f(o) / scale, r) * scale;
    };
    fld.check = [key, f, r, scale](const T& o) {
      return RangeProblem(key, f(const_cast<T&>(o)) / scale, r);
    };
    fld.write = [f, scale](const T& o) { return nlohmann::json(f(const_cast<T&>(o)) / scale); };
    fields_.push_back(std::move(fld));
    return *this;
  }
  static std::optional<std::string> RangeProblem(const std::string& key, double v, Range r) {
    const bool below = r.min_exclusive ? v <= r.min : v < r.min;
    if (std::isfinite(v) && !below && v <= r.max) return std::nullopt;
    return key + " = " + FormatValue(v) + " (" + DescribeRange(r) + ")";
  }

  std::vector<Field> fields_;
  std::vector<std::function<std::optional<std::string>(const T&)>> rules_;
  std::vector<std::pair<std::string, std::function<std::string()>>> sections_;
};

}  // namespace etasim
