#include "mote/checker.hpp"

#include <algorithm>
#include <cmath>

namespace mote {

void Checker::fail(const std::string& field, const std::string& rule, const std::string& value) {
    problems_.push_back({path(field), rule, value});
}

bool Checker::first_non_finite(const std::string& field) {
    if (std::find(non_finite_.begin(), non_finite_.end(), field) != non_finite_.end()) return false;
    non_finite_.push_back(field);
    return true;
}

bool Checker::finite(const std::string& field, float v) {
    if (std::isfinite(v)) return true;
    if (first_non_finite(field)) fail(field, "must be finite", format_value(v));
    return false;
}

bool Checker::finite(const std::string& field, double v) {
    if (std::isfinite(v)) return true;
    if (first_non_finite(field)) fail(field, "must be finite", format_value(v));
    return false;
}

bool Checker::finite(const std::string& field, vec3 v) {
    if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) return true;
    if (first_non_finite(field)) fail(field, "must be finite", format_value(v));
    return false;
}

void Checker::positive(const std::string& field, float v) {
    if (finite(field, v) && !(v > 0.0f)) fail(field, "must be > 0", format_value(v));
}

void Checker::non_negative(const std::string& field, float v) {
    if (finite(field, v) && !(v >= 0.0f)) fail(field, "must be >= 0", format_value(v));
}

void Checker::in_range(const std::string& field, float v, float lo, float hi) {
    if (finite(field, v) && !(v >= lo && v <= hi)) {
        fail(field, "must be in [" + format_value(lo) + ", " + format_value(hi) + "]", format_value(v));
    }
}

void Checker::each_positive(const std::string& field, vec3 v) {
    if (finite(field, v) && !(v.x > 0.0f && v.y > 0.0f && v.z > 0.0f)) fail(field, "each must be > 0", format_value(v));
}

void Checker::each_non_negative(const std::string& field, vec3 v) {
    if (finite(field, v) && !(v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f)) {
        fail(field, "each must be >= 0", format_value(v));
    }
}

void Checker::each_in_range(const std::string& field, vec3 v, float lo, float hi) {
    if (finite(field, v) && !(v.x >= lo && v.x <= hi && v.y >= lo && v.y <= hi && v.z >= lo && v.z <= hi)) {
        fail(field, "each must be in [" + format_value(lo) + ", " + format_value(hi) + "]", format_value(v));
    }
}

void Checker::non_zero(const std::string& field, vec3 v) {
    if (finite(field, v) && v == vec3{0.0f}) fail(field, "must not be zero", format_value(v));
}

void Checker::transform(const std::string& field, const Transform& t) {
    finite(field + ".position", t.position);
    const quat& q = t.orientation;
    const float length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!std::isfinite(length) || std::abs(length - 1.0f) > 1e-3f) {
        fail(field + ".orientation", "must be a unit quaternion",
             "[" + format_value(q.w) + ", " + format_value(q.x) + ", " + format_value(q.y) + ", " + format_value(q.z) +
                 "]");
    }
}

void Checker::value(const std::string& field, const FloatValue& v, Rule rule) {
    auto check = [&](const std::string& f, float x) {
        switch (rule) {
            case Rule::any: finite(f, x); break;
            case Rule::positive: positive(f, x); break;
            case Rule::unit_interval: in_range(f, x, 0.0f, 1.0f); break;
        }
    };
    if (!v.is_random()) {
        check(field + ".value", v.value);
        return;
    }
    check(field + ".min", v.min);
    check(field + ".max", v.max);
    if (std::isfinite(v.min) && std::isfinite(v.max) && v.min > v.max) {
        fail(field, "min must be <= max", "min " + format_value(v.min) + ", max " + format_value(v.max));
    }
}

void Checker::append(std::vector<Problem> more) {
    for (Problem& p : more) problems_.push_back(std::move(p));
}

}  // namespace mote
