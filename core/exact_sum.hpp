// A sum of doubles kept exactly (every bit of every term: Kulisch's long accumulator in 32-bit
// digits), so that its value does not depend on the order of the terms: a distributed run's sums
// over particles come out the same on any number of ranks and threads.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace geosph {

class ExactSum {
 public:
  // Digit k weighs 2^(32 k + kLowest): from below a subnormal's last bit (2^-1126 once its
  // mantissa is taken as a 53-bit integer) to past the largest double's first.
  static constexpr int kLowest = -1152;
  static constexpr int kDigits = 72;

  void add(double x) {
    if (x == 0.0) return;
    if (!std::isfinite(x)) {
      nonfinite_ += x;
      return;
    }
    int e = 0;
    const double m = std::frexp(x, &e);  // x = m 2^e, 0.5 <= |m| < 1
    const auto mantissa = static_cast<std::int64_t>(std::ldexp(m, 53));  // x = mantissa 2^(e - 53)
    const std::int64_t sign = mantissa < 0 ? -1 : 1;
    const auto u = static_cast<std::uint64_t>(mantissa < 0 ? -mantissa : mantissa);  // < 2^53
    const int shift = e - 53 - kLowest, digit = shift >> 5, bit = shift & 31;
    const std::uint64_t low = (u & kMask) << bit, high = (u >> 32) << bit;  // < 2^63, < 2^52
    digits_[digit] += sign * static_cast<std::int64_t>(low & kMask);
    digits_[digit + 1] += sign * static_cast<std::int64_t>((low >> 32) + (high & kMask));
    digits_[digit + 2] += sign * static_cast<std::int64_t>(high >> 32);
    if (++terms_ == kTermsBeforeCarry) carry();
  }

  // Digits [0, top) into [0, 2^32), the sign in the top one: one form for each value.
  void carry() {
    for (int k = 0; k + 1 < kDigits; ++k) {
      const std::int64_t c = digits_[k] >> 32;  // floor
      digits_[k] -= c * (std::int64_t{1} << 32);
      digits_[k + 1] += c;
    }
    terms_ = 0;
  }

  void merge(ExactSum other) {
    carry();
    other.carry();
    for (int k = 0; k < kDigits; ++k) digits_[k] += other.digits_[k];
    nonfinite_ += other.nonfinite_;
    terms_ = 2;  // at most twice the carried bound a digit: carry before 2^29 more terms
  }

  // The value, rounded the same way whatever order the terms came in.
  double value() const {
    ExactSum c = *this;
    c.carry();
    // A negative sum carries into every digit above it: take its magnitude, digits all small.
    const bool negative = c.digits_[kDigits - 1] < 0;
    if (negative) {
      for (auto& d : c.digits_) d = -d;
      c.carry();
    }
    double r = 0.0;
    for (int k = kDigits - 1; k >= 0; --k)
      if (c.digits_[k] != 0) r += std::ldexp(static_cast<double>(c.digits_[k]), 32 * k + kLowest);
    return (negative ? -r : r) + nonfinite_;
  }

  std::array<std::int64_t, kDigits>& digits() { return digits_; }
  double& nonfinite() { return nonfinite_; }

 private:
  static constexpr std::uint64_t kMask = 0xffffffffu;
  // A term adds below 2^33 to a digit: carried before 2^62.
  static constexpr std::int64_t kTermsBeforeCarry = std::int64_t{1} << 29;
  std::array<std::int64_t, kDigits> digits_{};
  double nonfinite_ = 0.0;
  std::int64_t terms_ = 0;
};

}  // namespace geosph
