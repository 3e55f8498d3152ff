#include "core/schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace carena {

std::string value_type_name(ValueType type) {
  switch (type) {
    case ValueType::Real: return "real";
    case ValueType::Integer: return "integer";
    case ValueType::Boolean: return "boolean";
    case ValueType::String: return "string";
    case ValueType::RealArray: return "array of reals";
    case ValueType::IntegerArray: return "array of integers";
    case ValueType::StringArray: return "array of strings";
  }
  return "?";
}

KeySpec::KeySpec(std::string name, ValueType type, std::optional<Value> fallback, std::string unit,
                 std::string doc)
    : name_(std::move(name)),
      type_(type),
      fallback_(std::move(fallback)),
      unit_(std::move(unit)),
      doc_(std::move(doc)) {}

KeySpec KeySpec::real(std::string name, double fallback, std::string unit, std::string doc) {
  return {std::move(name), ValueType::Real, Value(fallback), std::move(unit), std::move(doc)};
}
KeySpec KeySpec::integer(std::string name, std::int64_t fallback, std::string doc) {
  return {std::move(name), ValueType::Integer, Value(fallback), "", std::move(doc)};
}
KeySpec KeySpec::boolean(std::string name, bool fallback, std::string doc) {
  return {std::move(name), ValueType::Boolean, Value(fallback), "", std::move(doc)};
}
KeySpec KeySpec::string(std::string name, std::string fallback, std::string doc) {
  return {std::move(name), ValueType::String, Value(std::move(fallback)), "", std::move(doc)};
}
KeySpec KeySpec::reals(std::string name, std::vector<double> fallback, std::string unit,
                       std::string doc) {
  return {std::move(name), ValueType::RealArray, Value(std::move(fallback)), std::move(unit),
          std::move(doc)};
}
KeySpec KeySpec::integers(std::string name, std::vector<std::int64_t> fallback, std::string doc) {
  return {std::move(name), ValueType::IntegerArray, Value(std::move(fallback)), "", std::move(doc)};
}
KeySpec KeySpec::strings(std::string name, std::vector<std::string> fallback, std::string doc) {
  return {std::move(name), ValueType::StringArray, Value(std::move(fallback)), "", std::move(doc)};
}

KeySpec& KeySpec::range(double low, double high) {
  low_ = low;
  high_ = high;
  low_exclusive_ = false;
  return *this;
}
KeySpec& KeySpec::above(double low) {
  low_ = low;
  low_exclusive_ = true;
  return *this;
}
KeySpec& KeySpec::choices(std::vector<std::string> allowed) {
  allowed_ = std::move(allowed);
  return *this;
}
KeySpec& KeySpec::required() {
  fallback_.reset();
  return *this;
}
KeySpec& KeySpec::length(std::size_t count) {
  count_ = count;
  return *this;
}

namespace {
std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}
}  // namespace

std::string KeySpec::fallback_text() const {
  if (!fallback_) return "";
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
          return fmt::format("\"{}\"", v);
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          std::vector<std::string> quoted;
          quoted.reserve(v.size());
          for (const auto& s : v) quoted.push_back(fmt::format("\"{}\"", s));
          return fmt::format("[{}]", fmt::join(quoted, ", "));
        } else if constexpr (std::is_same_v<T, std::vector<double>> ||
                             std::is_same_v<T, std::vector<std::int64_t>>) {
          return fmt::format("[{}]", fmt::join(v, ", "));
        } else {
          return fmt::format("{}", v);
        }
      },
      *fallback_);
}

std::string KeySpec::range_text() const {
  if (!allowed_.empty()) return fmt::format("one of {}", fmt::join(allowed_, ", "));
  const bool has_low = !std::isinf(low_);
  const bool has_high = !std::isinf(high_);
  std::string text;
  if (has_low && has_high) {
    text = fmt::format("{} {}, <= {}", low_exclusive_ ? ">" : ">=", number_text(low_),
                       number_text(high_));
  } else if (has_low) {
    text = fmt::format("{} {}", low_exclusive_ ? ">" : ">=", number_text(low_));
  } else if (has_high) {
    text = fmt::format("<= {}", number_text(high_));
  }
  if (count_ > 0) text += (text.empty() ? "" : "; ") + fmt::format("{} elements", count_);
  return text;
}

SectionSchema::SectionSchema(std::string path, std::string doc, bool repeated)
    : path_(std::move(path)), doc_(std::move(doc)), repeated_(repeated) {}

SectionSchema& SectionSchema::add(KeySpec key) {
  if (find(key.name()) != nullptr) {
    throw Error(fmt::format("section [{}] declares key '{}' twice", path_, key.name()));
  }
  keys_.push_back(std::move(key));
  return *this;
}

const KeySpec* SectionSchema::find(const std::string& key) const {
  for (const auto& k : keys_) {
    if (k.name() == key) return &k;
  }
  return nullptr;
}

std::vector<std::string> SectionSchema::key_names() const {
  std::vector<std::string> names;
  for (const auto& k : keys_) names.push_back(k.name());
  return names;
}

SchemaRegistry& SchemaRegistry::instance() {
  static SchemaRegistry registry;
  return registry;
}

bool SchemaRegistry::add(SectionSchema schema) {
  if (find(schema.path()) != nullptr) {
    throw Error(fmt::format("section [{}] declared twice", schema.path()));
  }
  schemas_.push_back(std::move(schema));
  return true;
}

const SectionSchema* SchemaRegistry::find(const std::string& path) const {
  for (const auto& s : schemas_) {
    if (s.path() == path) return &s;
  }
  return nullptr;
}

std::vector<std::string> SchemaRegistry::children(const std::string& parent) const {
  std::vector<std::string> names;
  const std::string prefix = parent.empty() ? "" : parent + ".";
  for (const auto& s : schemas_) {
    if (s.path().rfind(prefix, 0) != 0) continue;
    const std::string rest = s.path().substr(prefix.size());
    if (!rest.empty() && rest.find('.') == std::string::npos) names.push_back(rest);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<const SectionSchema*> SchemaRegistry::all() const {
  std::vector<const SectionSchema*> out;
  for (const auto& s : schemas_) out.push_back(&s);
  std::sort(out.begin(), out.end(),
            [](const SectionSchema* a, const SectionSchema* b) { return a->path() < b->path(); });
  return out;
}

std::string SchemaRegistry::reference_markdown() const {
  std::string md =
      "# Case-file reference\n\n"
      "Generated by `carena docs case-reference` from the schemas each part declares next to its "
      "code; a test fails when this file is stale. Do not edit by hand.\n\n"
      "A case file is TOML. Numbers are in the unit shown; a string such as `\"24 kn\"` or "
      "`\"300 rpm\"` is converted to that unit, and a unit of the wrong kind is an error. Any "
      "key can be overridden with `carena run CASE --set section.key=value`.\n";
  for (const SectionSchema* s : all()) {
    md += fmt::format("\n## {}\n\n{}\n\n",
                      s->repeated() ? "[[" + s->path() + "]]" : "[" + s->path() + "]", s->doc());
    if (s->keys().empty()) {
      md += "(no keys of its own)\n";
      continue;
    }
    md += "| key | type | unit | default | allowed | description |\n";
    md += "|---|---|---|---|---|---|\n";
    for (const auto& k : s->keys()) {
      md += fmt::format(
          "| `{}` | {} | {} | {} | {} | {} |\n", k.name(), value_type_name(k.type()),
          k.unit().empty() ? "-" : k.unit(),
          k.is_required() ? std::string("**required**") : fmt::format("`{}`", k.fallback_text()),
          k.range_text(), k.doc());
    }
  }
  return md;
}

}  // namespace carena
