// validate(Curve) and validate(Gradient): the keys' count, order and values,
// for the core's curves, the renderer's and the editor's curve widgets.

#include <cmath>
#include <string>

#include "mote/checker.hpp"
#include "mote/curve.hpp"
#include "mote/format_value.hpp"
#include "mote/validate.hpp"

namespace mote {
namespace {

template <typename T>
std::string format(const T& v) {
    return format_value(v);
}

template <class Keys, class CheckValue>
void check_keys(Checker& c, const Keys& keys, CheckValue check_value) {
    if (keys.size() > kMaxCurveKeys) {
        c.fail("keys", "must have at most " + std::to_string(kMaxCurveKeys) + " keys", std::to_string(keys.size()));
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string key = "keys[" + std::to_string(i) + "]";
        c.finite(key + ".t", keys[i].t);
        check_value(key, keys[i]);
        if (i > 0 && std::isfinite(keys[i].t) && std::isfinite(keys[i - 1].t) && keys[i].t < keys[i - 1].t) {
            c.fail(key + ".t", "must be >= the previous key's t (" + format(keys[i - 1].t) + ")", format(keys[i].t));
        }
    }
}

}  // namespace

std::vector<Problem> validate(const Curve& curve, float lo, float hi, const std::string& path) {
    Checker c(path);
    check_keys(c, curve.keys, [&](const std::string& key, const CurveKey& k) {
        if (c.finite(key + ".value", k.value) && !(k.value >= lo && k.value <= hi)) {
            c.fail(key + ".value",
                   std::isinf(hi) ? "must be >= " + format(lo) : "must be in [" + format(lo) + ", " + format(hi) + "]",
                   format(k.value));
        }
    });
    return c.take();
}

std::vector<Problem> validate(const Gradient& gradient, const std::string& path) {
    Checker c(path);
    check_keys(c, gradient.keys,
               [&](const std::string& key, const GradientKey& k) { c.each_non_negative(key + ".color", k.color); });
    return c.take();
}

}  // namespace mote
