#pragma once
// Range checks for numeric command-line options, as CLI11 validators. CLI11's own conversions
// are too lenient for user input: strtoull takes "-1" for an unsigned 2^64 - 1, strtoll reads
// "010" as octal 8, strtold lets "1e400" through as a long double that becomes infinity in a
// double, and CLI::Range passes NaN (every comparison with it is false). These validators parse
// the text themselves (decimal integers; finite doubles), refuse what is out of range with a
// message naming the range, and hand CLI11 the canonical decimal form to convert. CLI11 prefixes
// the message with the option's name ("--steps: ..."), and main() exits with 2.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace matrvo::cli {

namespace detail {

inline std::string format_number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

// Decimal integer (optional sign, digits only). Empty string on success, else the reason.
inline std::string parse_decimal(const std::string& text, long long& out) {
    const char* b = text.data();
    const char* e = b + text.size();
    if (b != e && *b == '+') ++b;
    const auto [ptr, ec] = std::from_chars(b, e, out);
    if (ec == std::errc::result_out_of_range) return "integer out of range: " + text;
    if (ec != std::errc() || ptr != e || b == e) return "not an integer: '" + text + "'";
    return {};
}

}  // namespace detail

// An integer lo <= value <= hi.
inline CLI::Validator integer_in(long long lo, long long hi) {
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            long long v = 0;
            if (std::string why = detail::parse_decimal(text, v); !why.empty()) return why;
            if (v < lo || v > hi)
                return text + " is out of range (" + std::to_string(lo) + ".." +
                       std::to_string(hi) + ")";
            text = std::to_string(v);
            return {};
        },
        "INT in [" + std::to_string(lo) + ".." + std::to_string(hi) + "]");
}

// An unsigned 64-bit integer (seeds): digits only, no sign.
inline CLI::Validator unsigned_integer() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            unsigned long long v = 0;
            const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec == std::errc::result_out_of_range)
                return text + " is out of range (0..18446744073709551615)";
            if (ec != std::errc() || ptr != text.data() + text.size() || text.empty())
                return "not a non-negative integer: '" + text + "'";
            text = std::to_string(v);
            return {};
        },
        "UINT64");
}

// A finite number lo <= value <= hi (lo < value when lo_open).
inline CLI::Validator number_in(double lo, double hi, bool lo_open = false) {
    const std::string range = std::string(lo_open ? "(" : "[") + detail::format_number(lo) + ", " +
                              detail::format_number(hi) + "]";
    return CLI::Validator(
        [lo, hi, lo_open, range](std::string& text) -> std::string {
            errno = 0;
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size())
                return "not a number: '" + text + "'";
            // ERANGE also flags an underflow to zero, which is a number (0); an overflow is not.
            if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0))
                return "not a finite number: " + text;
            if (v < lo || v > hi || (lo_open && v <= lo)) return text + " is out of range " + range;
            return {};
        },
        "NUMBER in " + range);
}

}  // namespace matrvo::cli
