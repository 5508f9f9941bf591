// Shared pieces of the fabrication exports: options, the cut wing, text helpers.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bamboo/error.h"
#include "fabricate/parts.h"

namespace bamboo::fab {

Options::Options(const std::string& options_json) {
  const std::string text = options_json.empty() ? "{}" : options_json;
  json_ = nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json_.is_discarded() || !json_.is_object()) {
    throw InputError("options: expected a JSON object such as {\"sheet_width_mm\": 300}");
  }
}

double Options::number(const std::string& key, double fallback, double min, double max) {
  known_.insert(key);
  if (!json_.contains(key)) return fallback;
  const auto& value = json_.at(key);
  if (!value.is_number()) throw InputError("options." + key + ": expected a number");
  const double x = value.get<double>();
  if (!std::isfinite(x) || x < min || x > max) {
    throw InputError("options." + key + ": must be between " + num(min) + " and " + num(max) +
                     ", got " + num(x));
  }
  return x;
}

bool Options::flag(const std::string& key, bool fallback) {
  known_.insert(key);
  if (!json_.contains(key)) return fallback;
  if (!json_.at(key).is_boolean()) throw InputError("options." + key + ": expected true or false");
  return json_.at(key).get<bool>();
}

std::string Options::text(const std::string& key, const std::string& fallback,
                          const std::vector<std::string>& allowed) {
  known_.insert(key);
  if (!json_.contains(key)) return fallback;
  if (!json_.at(key).is_string()) throw InputError("options." + key + ": expected text");
  const std::string value = json_.at(key).get<std::string>();
  if (value.empty() || value.size() > 80) {
    throw InputError("options." + key + ": expected 1 to 80 characters");
  }
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError("options." + key + ": expected one of " + list + ", got '" + value + "'");
  }
  return value;
}

void Options::reject_unknown() const {
  for (const auto& item : json_.items()) {
    if (!known_.count(item.key())) throw InputError("options." + item.key() + ": unknown option");
  }
}

Extent extent_of(const std::vector<Eigen::Vector2d>& polygon) {
  Extent e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& p : polygon) {
    e.x_min = std::min(e.x_min, p.x());
    e.x_max = std::max(e.x_max, p.x());
    e.y_min = std::min(e.y_min, p.y());
    e.y_max = std::max(e.y_max, p.y());
  }
  return e;
}

std::vector<Eigen::Vector2d> clip_below_x(const std::vector<Eigen::Vector2d>& polygon,
                                          double x_cut) {
  std::vector<Eigen::Vector2d> out;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    const bool a_in = a.x() >= x_cut;
    const bool b_in = b.x() >= x_cut;
    if (a_in) out.push_back(a);
    // the edge crosses the cut line: keep the crossing, exactly on the line
    if (a_in != b_in) {
      const double u = (x_cut - a.x()) / (b.x() - a.x());
      out.emplace_back(x_cut, a.y() + u * (b.y() - a.y()));
    }
  }
  // drop repeated points (a vertex exactly on the line)
  std::vector<Eigen::Vector2d> unique;
  for (const auto& p : out) {
    if (unique.empty() || (p - unique.back()).norm() > 1e-12) unique.push_back(p);
  }
  while (unique.size() > 1 && (unique.front() - unique.back()).norm() <= 1e-12) unique.pop_back();
  return unique;
}

Extent strip_extent(const std::vector<Eigen::Vector2d>& polygon, double x_from, double x_to) {
  // clip to x >= x_from, then (mirrored) to x <= x_to
  std::vector<Eigen::Vector2d> strip = clip_below_x(polygon, x_from);
  for (auto& p : strip) p.x() = -p.x();
  strip = clip_below_x(strip, -x_to);
  for (auto& p : strip) p.x() = -p.x();
  return extent_of(strip);
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // control characters are not allowed in XML 1.0 text
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') out += c;
    }
  }
  return out;
}

std::string num(double value, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string mounting_label(const Wing& wing) {
  return "dir " + num(rad_to_deg(wing.mounting_direction_rad), 1) + "\u00b0, angle " +
         num(rad_to_deg(wing.mounting_angle_rad), 1) + "\u00b0";
}

LabelBox fit_label(const std::vector<Eigen::Vector2d>& piece, std::size_t longest_line_chars,
                   double max_font_mm, double min_font_mm, double x_from_mm) {
  const Extent e = extent_of(piece);
  constexpr int kSamples = 200;
  constexpr double kCharWidth = 0.62;  // of the font size, generous for sans-serif
  constexpr double kLines = 2.0, kLineGap = 1.25, kInset = 0.6;  // mm inset from the cut
  // the vertical interval inside the piece at x (the widest one if the outline is concave)
  auto column = [&](double x, double& lo, double& hi) {
    std::vector<double> ys;
    const std::size_t n = piece.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = piece[i];
      const Eigen::Vector2d& b = piece[(i + 1) % n];
      if ((a.x() <= x) != (b.x() <= x))
        ys.push_back(a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y()));
    }
    std::sort(ys.begin(), ys.end());
    lo = hi = 0.0;
    for (std::size_t i = 0; i + 1 < ys.size(); i += 2) {
      if (ys[i + 1] - ys[i] > hi - lo) lo = ys[i], hi = ys[i + 1];
    }
  };
  for (double font = max_font_mm; font >= min_font_mm - 1e-9; font -= 0.2) {
    const double need_w = longest_line_chars * kCharWidth * font + 2 * kInset;
    const double need_h = (kLines - 1) * kLineGap * font + font + 2 * kInset;
    // slide a window of width need_w along x; the common interval must be tall enough
    const double step = e.width() / kSamples;
    const int window = static_cast<int>(std::ceil(need_w / step));
    const int first = std::max(0, static_cast<int>((x_from_mm - e.x_min) / step));
    for (int start = first; start + window <= kSamples; ++start) {
      double lo = -1e300, hi = 1e300;
      for (int k = start; k <= start + window; ++k) {
        double a = 0.0, b = 0.0;
        column(e.x_min + (k + 0.5) * step, a, b);
        lo = std::max(lo, a);
        hi = std::min(hi, b);
      }
      if (hi - lo >= need_h) {
        return {true, e.x_min + (start + 0.5) * step + kInset, 0.5 * (lo + hi), font};
      }
    }
  }
  return {};
}

}  // namespace bamboo::fab
