// SPDX-License-Identifier: MIT
#include "app/case/units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

namespace hemosph::app {
namespace {

struct UnitDef {
  std::string_view symbol;
  double factor;  // to SI
  Dimension dimension;
};

// Base and derived symbols. Longer symbols that could be misread as prefix + unit are listed whole
// (min, mmHg, Pa, mol).
constexpr Dimension kLen = dim::length, kMass = dim::mass, kTime = dim::time;
constexpr Dimension kAmount{{0, 0, 0, 1, 0}}, kTemp{{0, 0, 0, 0, 1}};
const UnitDef kUnits[] = {
    {"m", 1.0, kLen},
    {"g", 1e-3, kMass},
    {"s", 1.0, kTime},
    {"min", 60.0, kTime},
    {"h", 3600.0, kTime},
    {"mol", 1.0, kAmount},
    {"K", 1.0, kTemp},
    {"N", 1.0, dim::force},
    {"Pa", 1.0, dim::pressure},
    {"bar", 1e5, dim::pressure},
    {"mmHg", 133.322387415, dim::pressure},
    {"P", 0.1, dim::dynamic_viscosity},  // poise; cP = mPa*s
    {"J", 1.0, Dimension{{2, 1, -2, 0, 0}}},
    {"W", 1.0, Dimension{{2, 1, -3, 0, 0}}},
    {"Hz", 1.0, Dimension{{0, 0, -1, 0, 0}}},
    {"L", 1e-3, Dimension{{3, 0, 0, 0, 0}}},
    {"rad", 1.0, dim::none},
    {"deg", std::numbers::pi / 180.0, dim::none},
    {"%", 0.01, dim::none},
};

struct Prefix {
  std::string_view symbol;
  double factor;
};
const Prefix kPrefixes[] = {{"f", 1e-15},       {"p", 1e-12},       {"n", 1e-9}, {"u", 1e-6},
                            {"\xC2\xB5", 1e-6}, {"\xCE\xBC", 1e-6}, {"m", 1e-3}, {"c", 1e-2},
                            {"d", 1e-1},        {"k", 1e3},         {"M", 1e6},  {"G", 1e9}};

const UnitDef* find_unit(std::string_view s) {
  for (const auto& u : kUnits)
    if (u.symbol == s) return &u;
  return nullptr;
}

class Parser {
 public:
  explicit Parser(std::string_view s) : s_(s) {}
  std::string error;

  bool parse_expression(double& factor, Dimension& d) {
    if (!parse_factor(factor, d)) return false;
    for (;;) {
      skip_space();
      if (at_end() || (peek() != '*' && peek() != '/')) return true;
      const bool divide = peek() == '/';
      ++pos_;
      double f2 = 1.0;
      Dimension d2;
      if (!parse_factor(f2, d2)) return false;
      factor = divide ? factor / f2 : factor * f2;
      d = divide ? d * d2.power(-1) : d * d2;
    }
  }
  bool at_end() {
    skip_space();
    return pos_ >= s_.size();
  }

 private:
  char peek() const { return s_[pos_]; }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }

  bool parse_factor(double& factor, Dimension& d) {
    skip_space();
    if (at_end()) return fail("unit expected after an operator");
    if (peek() == '(') {
      ++pos_;
      if (!parse_expression(factor, d)) return false;
      skip_space();
      if (at_end() || peek() != ')') return fail("missing ')'");
      ++pos_;
    } else if (!parse_symbol(factor, d)) {
      return false;
    }
    skip_space();
    if (!at_end() && peek() == '^') {
      ++pos_;
      skip_space();
      int n = 0;
      const char* b = s_.data() + pos_;
      const char* e = s_.data() + s_.size();
      if (b != e && *b == '+') ++b;
      auto [ptr, ec] = std::from_chars(b, e, n);
      if (ec != std::errc() || ptr == b) return fail("integer exponent expected after '^'");
      pos_ = static_cast<std::size_t>(ptr - s_.data());
      factor = std::pow(factor, n);
      d = d.power(n);
    }
    return true;
  }

  bool parse_symbol(double& factor, Dimension& d) {
    const std::size_t start = pos_;
    while (pos_ < s_.size()) {
      const unsigned char c = static_cast<unsigned char>(s_[pos_]);
      if (std::isalpha(c) || c == '%' || c >= 0x80)
        ++pos_;
      else
        break;
    }
    const std::string_view sym = s_.substr(start, pos_ - start);
    if (sym.empty()) return fail("unit symbol expected at '" + std::string(s_.substr(start)) + "'");
    if (const UnitDef* u = find_unit(sym)) {
      factor = u->factor;
      d = u->dimension;
      return true;
    }
    for (const auto& p : kPrefixes) {
      if (sym.size() > p.symbol.size() && sym.substr(0, p.symbol.size()) == p.symbol) {
        if (const UnitDef* u = find_unit(sym.substr(p.symbol.size()))) {
          if (u->dimension.dimensionless() || u->symbol == "min" || u->symbol == "h" || u->symbol == "mmHg") break;
          factor = p.factor * u->factor;
          d = u->dimension;
          return true;
        }
      }
    }
    return fail("unknown unit '" + std::string(sym) +
                "' (known: m g s min h mol K N Pa bar mmHg P J W Hz L rad deg %, with prefixes f p n u m c d k M G)");
  }

  bool fail(std::string why) {
    error = std::move(why);
    return false;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string Dimension::to_string() const {
  static constexpr std::string_view names[5] = {"m", "kg", "s", "mol", "K"};
  std::string num, den;
  int n_den = 0;
  for (int k : {1, 0, 2, 3, 4}) {  // kg first reads naturally: kg/(m*s^2)
    const int p = e[static_cast<std::size_t>(k)];
    if (p == 0) continue;
    std::string& out = p > 0 ? num : den;
    if (p < 0) ++n_den;
    if (!out.empty()) out += "*";
    out += names[k];
    if (std::abs(p) != 1) out += "^" + std::to_string(std::abs(p));
  }
  if (num.empty() && den.empty()) return "1 (dimensionless)";
  if (num.empty()) num = "1";
  if (den.empty()) return num;
  return num + "/" + (n_den > 1 ? "(" + den + ")" : den);
}

std::optional<Quantity> parse_quantity(std::string_view text, std::string* error) {
  auto set_error = [&](std::string why) {
    if (error) *error = std::move(why);
    return std::nullopt;
  };
  std::size_t b = 0;
  while (b < text.size() && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  text.remove_prefix(b);
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ptr == text.data()) {
    if (!text.empty() && text[0] == '+') return parse_quantity(text.substr(1), error);
    return set_error("a number is expected, got '" + std::string(text) + "'");
  }
  if (ec == std::errc::result_out_of_range) return set_error("number out of range: '" + std::string(text) + "'");
  if (!std::isfinite(value)) return set_error("the number must be finite, got '" + std::string(text) + "'");
  const std::string_view rest = text.substr(static_cast<std::size_t>(ptr - text.data()));
  Parser parser(rest);
  if (parser.at_end()) return Quantity{value, Dimension{}};
  double factor = 1.0;
  Dimension d;
  if (!parser.parse_expression(factor, d)) return set_error(parser.error);
  if (!parser.at_end()) return set_error("unexpected text after the unit in '" + std::string(text) + "'");
  const double v = value * factor;
  if (!std::isfinite(v)) return set_error("value out of range after unit conversion: '" + std::string(text) + "'");
  return Quantity{v, d};
}

}  // namespace hemosph::app
