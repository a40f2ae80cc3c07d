// Tick positions and labels: Heckbert's nice numbers on linear axes ("Nice numbers for graph
// labels", Graphics Gems, 1990), decades with 2..9 minor ticks on log axes.
#include <cmath>
#include <cstdio>

#include "clogbox/render/plot.h"

namespace clogbox::render {
namespace {

// Relative tolerance for "is this tick inside the range": ticks are k * step, and k * step may
// miss an end that is itself a multiple of step by one ulp.
constexpr double kEps = 1e-9;

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  // "-0.0" (a tick at -1e-17, or -0.0 itself) reads as a different number from "0.0".
  if (s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos) s.erase(0, 1);
  return s;
}

std::string superscript(int n) {
  static const char* const kDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string digits = std::to_string(n < 0 ? -n : n), out = n < 0 ? "⁻" : "";
  for (char c : digits) out += kDigits[c - '0'];
  return out;
}

// m x 10^k for a small integer m, written as the decade labels are.
std::string multiple_label(int m, int k) {
  if (m == 1) return decade_label(k);
  if (k >= 0 && k <= 3) return std::to_string(m) + std::string(static_cast<size_t>(k), '0');
  if (k < 0 && k >= -3) return fixed(m * std::pow(10.0, k), -k);
  return std::to_string(m) + "×10" + superscript(k);
}

}  // namespace

double nice_number(double x, bool round) {
  if (!(x > 0) || !std::isfinite(x)) return 0;
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);
  double nice;
  if (round)
    nice = fraction < 1.5 ? 1 : fraction < 3 ? 2 : fraction < 7 ? 5 : 10;
  else
    nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return nice * std::pow(10.0, exponent);
}

std::vector<Tick> linear_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return {};
  if (target < 1) target = 1;
  // One rounding of span / target (Heckbert rounds the span first, which can halve the ticks:
  // [-0.03, 1.03] would get a step of 0.5).
  const double step = nice_number((hi - lo) / target, true);
  if (!(step > 0)) return {};
  // As many decimals as the step has (a step of 0.05 needs two), never negative.
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + kEps)));
  std::vector<Tick> ticks;
  const auto first = static_cast<long long>(std::ceil(lo / step - kEps));
  const auto last = static_cast<long long>(std::floor(hi / step + kEps));
  for (long long k = first; k <= last; ++k) {
    const double v = static_cast<double>(k) * step;
    ticks.push_back({v, fixed(v, decimals), true});
  }
  return ticks;
}

std::string decade_label(int k) {
  // Built by appending: GCC 12 warns (-Wrestrict, a false positive) on "literal" + std::string.
  std::string out = "1";
  if (k >= 0 && k <= 3) return out.append(static_cast<size_t>(k), '0');
  if (k < 0 && k >= -3) return fixed(std::pow(10.0, k), -k);
  return out.append("0").append(superscript(k));
}

std::vector<Tick> log_ticks(double lo, double hi) {
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi)) return {};
  const double llo = std::log10(lo), lhi = std::log10(hi);
  const int kmin = static_cast<int>(std::ceil(llo - kEps));
  const int kmax = static_cast<int>(std::floor(lhi + kEps));
  const int decades = kmax - kmin + 1;
  // At most about 8 labelled decades: a talk-size label is wider than a decade on a long axis.
  const int stride = decades > 8 ? (decades + 7) / 8 : 1;
  const bool label_multiples = decades < 2;  // too few decades to read the axis from them alone
  std::vector<Tick> ticks;
  const auto inside = [&](double v) { return v >= lo * (1 - kEps) && v <= hi * (1 + kEps); };
  for (int k = static_cast<int>(std::floor(llo)); k <= kmax; ++k) {
    const double decade = std::pow(10.0, k);
    for (int m = 1; m <= 9; ++m) {
      const double v = m * decade;
      if (!inside(v)) continue;
      if (m == 1) {
        const bool labelled = (k - kmin) % stride == 0;
        ticks.push_back({v, labelled ? decade_label(k) : "", labelled});
      } else if (label_multiples && (m == 2 || m == 5)) {
        ticks.push_back({v, multiple_label(m, k), true});
      } else {
        ticks.push_back({v, "", false});
      }
    }
  }
  return ticks;
}

}  // namespace clogbox::render
