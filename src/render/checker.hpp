#pragma once
// Collects validation problems with field paths, as the core's validate()
// reports them ("color.gradient.keys[2].t: must be in [0, 1], got 1.5").

#include <algorithm>
#include <string>
#include <vector>

#include "mote/format_value.hpp"
#include "mote/math.hpp"
#include "mote/validate.hpp"

namespace mote::render::detail {

// The core's formatter, so render messages read like the core's ("1000000000", not "1e+09").
inline std::string format(float v) { return mote::format_value(v); }
inline std::string format(vec3 v) { return mote::format_value(v); }

class Checker {
public:
    explicit Checker(std::string prefix) : prefix_(std::move(prefix)) {}

    std::string path(const std::string& field) const { return prefix_.empty() ? field : prefix_ + "." + field; }

    void fail(const std::string& field, const std::string& rule, const std::string& value) {
        problems_.push_back({path(field), rule, value});
    }
    // A field is checked for finiteness once on its own and again by its
    // range rule: its problem is reported the first time only.
    bool finite(const std::string& field, float v) {
        if (std::isfinite(v)) return true;
        if (first_non_finite(field)) fail(field, "must be finite", format(v));
        return false;
    }
    bool finite(const std::string& field, vec3 v) {
        if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) return true;
        if (first_non_finite(field)) fail(field, "must be finite", format(v));
        return false;
    }
    void positive(const std::string& field, float v) {
        if (finite(field, v) && !(v > 0.0f)) fail(field, "must be > 0", format(v));
    }
    void non_negative(const std::string& field, float v) {
        if (finite(field, v) && !(v >= 0.0f)) fail(field, "must be >= 0", format(v));
    }
    void in_range(const std::string& field, float v, float lo, float hi) {
        if (finite(field, v) && !(v >= lo && v <= hi)) {
            fail(field, "must be in [" + format(lo) + ", " + format(hi) + "]", format(v));
        }
    }
    void each_in_range(const std::string& field, vec3 v, float lo, float hi) {
        if (finite(field, v) && !(v.x >= lo && v.x <= hi && v.y >= lo && v.y <= hi && v.z >= lo && v.z <= hi)) {
            fail(field, "each must be in [" + format(lo) + ", " + format(hi) + "]", format(v));
        }
    }
    void each_non_negative(const std::string& field, vec3 v) {
        if (finite(field, v) && !(v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f)) fail(field, "each must be >= 0", format(v));
    }
    void each_positive(const std::string& field, vec3 v) {
        if (finite(field, v) && !(v.x > 0.0f && v.y > 0.0f && v.z > 0.0f)) fail(field, "each must be > 0", format(v));
    }
    void non_zero(const std::string& field, vec3 v) {
        if (finite(field, v) && v == vec3{0.0f}) fail(field, "must not be zero", format(v));
    }
    void append(std::vector<Problem> more) {
        for (Problem& p : more) problems_.push_back(std::move(p));
    }

    std::vector<Problem> take() { return std::move(problems_); }

private:
    bool first_non_finite(const std::string& field) {
        if (std::find(non_finite_.begin(), non_finite_.end(), field) != non_finite_.end()) return false;
        non_finite_.push_back(field);
        return true;
    }

    std::string prefix_;
    std::vector<Problem> problems_;
    std::vector<std::string> non_finite_;  // fields reported as not finite (searched: few per desc)
};

}  // namespace mote::render::detail
