#pragma once
/// The one way Mote's validate() functions collect problems, for the core's
/// descs, scenes and states and the renderer's looks alike, so that every
/// message reads the same: the field's path, the rule, the value found
/// ("color.gradient.keys[2].t: must be in [0, 1], got 1.5"). A host
/// validating its own settings can use it too.

#include <cstddef>
#include <string>
#include <vector>

#include "mote/format_value.hpp"
#include "mote/math.hpp"
#include "mote/validate.hpp"
#include "mote/value.hpp"

namespace mote {

class Checker {
public:
    /// `prefix` goes before every field's path ("emitter" gives "emitter.spawning.rate").
    explicit Checker(std::string prefix = {}) : prefix_(std::move(prefix)) {}

    std::string path(const std::string& field) const { return prefix_.empty() ? field : prefix_ + "." + field; }

    void fail(const std::string& field, const std::string& rule, const std::string& value);

    // A field is checked for finiteness once on its own and again by its
    // range rule: its problem is reported the first time only. Each returns
    // whether the value is finite, so a range rule can skip a NaN.
    bool finite(const std::string& field, float v);
    bool finite(const std::string& field, double v);
    bool finite(const std::string& field, vec3 v);

    void positive(const std::string& field, float v);                      // > 0
    void non_negative(const std::string& field, float v);                  // >= 0
    void in_range(const std::string& field, float v, float lo, float hi);  // [lo, hi]
    void each_positive(const std::string& field, vec3 v);
    void each_non_negative(const std::string& field, vec3 v);
    void each_in_range(const std::string& field, vec3 v, float lo, float hi);
    void non_zero(const std::string& field, vec3 v);
    /// A placement: `field`.position finite, `field`.orientation a unit
    /// quaternion (length within 1e-3).
    void transform(const std::string& field, const Transform& t);

    /// What a fixed-or-random value's number (or both ends) must obey; min <= max.
    enum class Rule { any, positive, unit_interval };
    void value(const std::string& field, const FloatValue& v, Rule rule);

    /// One rule over a whole column: the first value that breaks it is
    /// reported by index, with how many do, so that a file of a million NaNs
    /// gives one problem and not a million. `breaks(value)` is true for a bad one.
    template <typename T, typename Breaks>
    void column(const std::string& field, const std::vector<T>& values, const std::string& rule, Breaks breaks) {
        std::size_t first = values.size(), count = 0;
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (!breaks(values[i])) continue;
            if (count++ == 0) first = i;
        }
        if (count == 0) return;
        std::string found = item(values[first]);
        if (count > 1)
            found += " (" + std::to_string(count) + " of the " + std::to_string(values.size()) + " values break it)";
        fail(field + "[" + std::to_string(first) + "]", rule, found);
    }

    /// Another validate()'s problems, paths as they are.
    void append(std::vector<Problem> more);

    bool ok() const { return problems_.empty(); }
    std::vector<Problem> take() { return std::move(problems_); }

private:
    static std::string item(float v) { return format_value(v); }
    static std::string item(std::uint32_t v) { return std::to_string(v); }
    bool first_non_finite(const std::string& field);

    std::string prefix_;
    std::vector<Problem> problems_;
    std::vector<std::string> non_finite_;  // fields reported as not finite (searched: few per desc)
};

}  // namespace mote
