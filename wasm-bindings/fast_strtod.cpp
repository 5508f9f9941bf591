// strtod for the wasm module, linked in place of musl's with -Wl,--wrap=strtod
// (wasm-bindings/CMakeLists.txt): every number with a point or an exponent read from a file
// goes through it (nlohmann's parser reads integers itself; the CSV reader). Under Emscripten
// musl converts in software 128-bit long double, 0.57 us a number against glibc's 0.045
// natively (docs/toolchain.md).
//
// Most numbers people and the app's writers produce are short decimals, which Clinger's fast
// path converts exactly: a significand of at most 2^53 times, or divided by, a power of ten
// up to 1e22 (each exact as a double) is one IEEE operation on exact operands, so correctly
// rounded: the same double as any correct strtod, glibc's and musl's included. Everything
// else (more digits, larger exponents, hex, inf, nan, leading spaces, a dangling exponent)
// goes to musl's strtod.
#include <cstdint>

extern "C" double __real_strtod(const char* text, char** end);

namespace {

constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kMaxExactPower = 22;
constexpr std::uint64_t kMaxExactSignificand = std::uint64_t(1) << 53;
constexpr int kMaxDigits = 19;  // 19 decimal digits always fit a uint64_t

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// [+-]digits[.digits][(e|E)[+-]digits], at least one digit before the exponent, with the
// conditions above; false leaves the number to musl
bool short_decimal(const char* text, double* value, const char** end) {
  const char* p = text;
  const bool negative = *p == '-';
  if (*p == '-' || *p == '+') ++p;
  if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) return false;  // hexadecimal
  std::uint64_t significand = 0;
  int digits = 0;    // significant digits taken (leading zeros are not)
  int exponent = 0;  // of ten, for the digits taken
  bool any_digit = false;
  const auto take = [&](char c) {
    any_digit = true;
    if (significand == 0 && c == '0') return true;
    if (++digits > kMaxDigits) return false;
    significand = significand * 10 + std::uint64_t(c - '0');
    return true;
  };
  for (; is_digit(*p); ++p)
    if (!take(*p)) return false;
  if (*p == '.') {
    for (++p; is_digit(*p); ++p, --exponent)
      if (!take(*p)) return false;
  }
  if (!any_digit) return false;
  if (*p == 'e' || *p == 'E') {
    const char* q = p + 1;
    const bool minus = *q == '-';
    if (*q == '-' || *q == '+') ++q;
    if (!is_digit(*q)) return false;
    int e = 0;
    for (; is_digit(*q); ++q) {
      if (e > 1000) return false;
      e = e * 10 + (*q - '0');
    }
    exponent += minus ? -e : e;
    p = q;
  }
  if (significand > kMaxExactSignificand) return false;
  if (exponent < -kMaxExactPower || exponent > kMaxExactPower) return false;
  const double v = double(significand);
  const double magnitude = exponent < 0 ? v / kPowersOfTen[-exponent] : v * kPowersOfTen[exponent];
  *value = negative ? -magnitude : magnitude;
  *end = p;
  return true;
}

}  // namespace

extern "C" double __wrap_strtod(const char* text, char** end) {
  double value;
  const char* stop;
  if (!short_decimal(text, &value, &stop)) return __real_strtod(text, end);
  if (end) *end = const_cast<char*>(stop);
  return value;
}
