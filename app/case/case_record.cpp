// SPDX-License-Identifier: MIT
#include "app/case/case_record.hpp"
#include "app/case/schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

namespace hemosph::app {

namespace {

std::string number(double v) { return fmt::format("{:.17g}", v); }

// A key's value as the getters give it (after the overrides, the default where absent), in
// canonical text: quantities and vectors in SI with 17 digits.
std::string value_text(const CaseReader& r, const KeySpec& k, const std::string& path) {
  const std::string none = k.computed_default.empty() ? "(absent)" : "(computed)";
  switch (k.kind) {
    case ValueKind::quantity: {
      const auto v = r.optional_quantity(path);
      return v ? number(*v) : none;
    }
    case ValueKind::vector: {
      const auto v = r.optional_vector(path);
      if (!v) return none;
      std::vector<std::string> parts;
      for (double x : *v) parts.push_back(number(x));
      return fmt::format("[{}]", fmt::join(parts, ", "));
    }
    case ValueKind::integer: {
      const auto v = r.optional_integer(path);
      return v ? std::to_string(*v) : none;
    }
    case ValueKind::boolean:
      return r.has(path) || !k.default_value.empty() ? (r.boolean(path) ? "true" : "false") : none;
    case ValueKind::choice:
    case ValueKind::text: return r.optional_text(path).value_or(none);
    case ValueKind::axes: {
      std::string axes;
      for (int a : r.axes(path)) axes += static_cast<char>('x' + a);
      return "[" + axes + "]";
    }
    case ValueKind::overrides: return fmt::format("{}", fmt::join(r.overrides(path), " "));
    default: {  // constants, expressions: their text
      const std::string raw = r.raw(path);
      return raw.empty() ? none : raw;
    }
  }
}

// Every schema key under `prefix` (a section, or a list entry such as "walls[2]").
void resolve(const CaseReader& r, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  const std::string norm = normalise_path(prefix);
  for (const auto& k : case_schema()) {
    const std::size_t dot = k.path.rfind('.');
    if ((dot == std::string::npos ? std::string() : k.path.substr(0, dot)) != norm) continue;
    const std::string leaf = k.path.substr(norm.empty() ? 0 : norm.size() + 1);
    const std::string path = prefix.empty() ? leaf : prefix + "." + leaf;
    if (k.kind == ValueKind::section) {
      resolve(r, path, out);
    } else if (k.kind == ValueKind::list) {
      const std::size_t n = r.list_size(path);
      out.emplace_back(path, fmt::format("{} entries", n));
      for (std::size_t i = 0; i < n; ++i) resolve(r, fmt::format("{}[{}]", path, i), out);
    } else {
      out.emplace_back(path, value_text(r, k, path));
    }
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> resolved_keys(const CaseReader& reader) {
  std::vector<std::pair<std::string, std::string>> out;
  resolve(reader, "", out);
  return out;
}

CaseRecord record_of(const CaseReader& reader) {
  CaseRecord r{reader.file(), resolved_keys(reader), reader.sets()};
  for (auto& [key, value] : r.keys) {  // one line per key in keys_text: no tab or newline inside
    std::string escaped;
    for (char c : value) escaped += c == '\n' ? std::string("\\n") : c == '\t' ? std::string("\\t") : std::string(1, c);
    value = escaped;
  }
  return r;
}

bool may_change_on_restart(const std::string& path) {
  auto starts = [&](const char* prefix) { return path.rfind(prefix, 0) == 0; };
  // output.axial_bins shapes the vessel probe's saved state: it stays.
  return path == "time.end" || path == "time.max_steps" || path == "name" || path == "description" ||
         (starts("output.") && path != "output.axial_bins") || starts("checks.");
}

namespace {

// The numbers of a canonical value ("1.5", "[0, 2.5e-05]"); empty if it is not numeric.
std::vector<double> numbers_of(const std::string& v) {
  std::vector<double> out;
  std::string t = v;
  if (t.size() >= 2 && t.front() == '[' && t.back() == ']') t = t.substr(1, t.size() - 2);
  std::size_t i = 0;
  while (i <= t.size()) {
    std::size_t end = t.find(',', i);
    if (end == std::string::npos) end = t.size();
    const std::string item = t.substr(i, end - i);
    char* stop = nullptr;
    const double x = std::strtod(item.c_str(), &stop);
    if (item.empty() || stop == item.c_str() || std::string(stop).find_first_not_of(' ') != std::string::npos)
      return {};
    out.push_back(x);
    i = end + 1;
  }
  return out;
}

// Equal text, or the same numbers to 1e-12: 40 um and 0.04 mm convert to SI a rounding apart.
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const auto x = numbers_of(a), y = numbers_of(b);
  if (x.empty() || x.size() != y.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::abs(x[k] - y[k]) > 1e-12 * std::max(std::abs(x[k]), std::abs(y[k]))) return false;
  return true;
}

}  // namespace

std::vector<std::string> physics_differences(const CaseRecord& checkpoint, const CaseRecord& now) {
  std::map<std::string, std::pair<std::string, std::string>> both;
  for (const auto& [k, v] : checkpoint.keys) both[k] = {v, "(absent)"};
  for (const auto& [k, v] : now.keys) {
    auto [it, fresh] = both.try_emplace(k, "(absent)", v);
    if (!fresh) it->second.second = v;
  }
  // A key the checkpoint lacks because it is newer than the build that wrote it (one without list
  // index, so its schema default applies) is the same physics while it stays at that default.
  auto newer_key_at_default = [](const std::string& k, const std::pair<std::string, std::string>& v) {
    if (v.first != "(absent)" || k.find('[') != std::string::npos) return false;
    const KeySpec* spec = find_key_spec(k);
    return spec != nullptr && !spec->default_value.empty() && same_value(spec->default_value, v.second);
  };
  std::vector<std::string> out;
  for (const auto& [k, v] : both)
    if (!same_value(v.first, v.second) && !may_change_on_restart(k) && !newer_key_at_default(k, v))
      out.push_back(fmt::format("{}: {} in the checkpoint, {} now", k, v.first, v.second));
  return out;
}

std::string keys_text(const CaseRecord& r) {
  std::string out;
  for (const auto& [k, v] : r.keys) out += k + "\t" + v + "\n";
  return out;
}

std::vector<std::pair<std::string, std::string>> keys_from_text(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t end = text.find('\n', i);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(i, end - i);
    const std::size_t tab = line.find('\t');
    if (tab != std::string::npos) out.emplace_back(line.substr(0, tab), line.substr(tab + 1));
    i = end + 1;
  }
  return out;
}

}  // namespace hemosph::app
