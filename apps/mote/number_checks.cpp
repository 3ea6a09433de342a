#include "number_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace mote::cli {
namespace {

std::string bound(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.15g", value);
    return text;
}

std::string interval(const std::string& min, const std::string& max) { return "[" + min + ", " + max + "]"; }

// A leading '+' is dropped: std::from_chars takes none, people write one.
std::string_view unsigned_text(const std::string& text) {
    std::string_view view(text);
    if (!view.empty() && view.front() == '+') view.remove_prefix(1);
    return view;
}

}  // namespace

CLI::Validator whole_number(std::int64_t min, std::uint64_t max) {
    const std::string range = interval(std::to_string(min), std::to_string(max));
    const std::string rule = "must be a whole number in " + range + ", got ";
    CLI::Validator validator(
        [min, max, rule](std::string& text) -> std::string {
            std::string_view digits(text);
            const bool negative = !digits.empty() && digits.front() == '-';
            if (negative)
                digits.remove_prefix(1);
            else
                digits = unsigned_text(text);
            // Digits only: from_chars would stop at "1.5"'s dot or "1e3"'s e.
            if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos) {
                return rule + text;
            }
            std::uint64_t magnitude = 0;
            const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), magnitude);
            if (error != std::errc{} || end != digits.data() + digits.size()) return rule + text;  // past 2^64 - 1
            if (negative && magnitude != 0) {
                // |min| computed without overflowing at INT64_MIN.
                if (min >= 0 || magnitude > std::uint64_t(-(min + 1)) + 1) return rule + text;
            } else if (magnitude > max || (min > 0 && magnitude < std::uint64_t(min))) {
                return rule + text;
            }
            text = (negative && magnitude != 0 ? "-" : "") + std::to_string(magnitude);
            return {};
        },
        "whole number in " + range);
    return validator;
}

CLI::Validator real_number(double min, double max) {
    const std::string range = interval(bound(min), bound(max));
    const std::string rule = "must be a finite number in " + range + ", got ";
    return CLI::Validator(
        [min, max, rule](std::string& text) -> std::string {
            std::string_view number(text);
            if (number.size() > 1 && number.front() == '+' && number[1] != '-') number.remove_prefix(1);
            double value = 0.0;
            const auto [end, error] =
                std::from_chars(number.data(), number.data() + number.size(), value, std::chars_format::general);
            if (number.empty() || error != std::errc{} || end != number.data() + number.size()) return rule + text;
            if (!std::isfinite(value) || value < min || value > max) return rule + text;
            text = std::string(number);
            return {};
        },
        "number in " + range);
}

}  // namespace mote::cli
