// validate(WorldState): every rule World::restore_state and the updates after
// it rely on, in one place, so that `mote validate`, resuming a snapshot and
// restoring a state can never disagree about what a valid state is. A state
// that World::capture_state() gave always passes; the rules refuse what no
// run can produce (NaN, negative radii, particles born in the future, more
// than max_particles), which would otherwise crash, stall or spread NaN.

#include "mote/validate_state.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <string>

#include "mote/checker.hpp"
#include "mote/format_value.hpp"

#include "initial_columns.hpp"

namespace mote {
namespace {

template <typename T>
std::string format(const T& v) {
    return format_value(v);
}

// A time (clock, accumulator): finite and in [0, kMaxStateTime].
void check_time(Checker& c, const std::string& path, double v) {
    if (c.finite(path, v) && !(v >= 0.0 && v <= kMaxStateTime)) {
        c.fail(path, "must be in [0, " + std::to_string(std::int64_t(kMaxStateTime)) + "]", format(v));
    }
}

bool stores_lifetime(const EmitterDesc& d) { return d.instantiation.lifetime.mode == Lifetime::Mode::random; }
bool has_collider(const EmitterDesc& d) { return d.physics.collider.type != ColliderType::none; }
bool stores_inv_mass(const EmitterDesc& d) { return has_collider(d) && d.physics.collider.mass.is_random(); }
bool stores_radius(const EmitterDesc& d) {
    return d.physics.collider.type == ColliderType::sphere && d.physics.collider.radius.is_random();
}
bool stores_restitution(const EmitterDesc& d) { return has_collider(d) && d.physics.collider.restitution.is_random(); }

constexpr int kOptional = 8;
const char* const kOptionalNames[kOptional] = {"lifetime", "inv_mass", "radius",           "restitution",
                                               "rotation", "size",     "angular_velocity", "color"};

// The optional columns' stored flags and sizes, floats and whole numbers alike.
struct OptionalShape {
    bool stored = false;
    std::size_t size = 0;
};

std::array<OptionalShape, kOptional> optional_columns(const ParticleState& p) {
    auto shape = [](const auto& column) { return OptionalShape{column.stored, column.values.size()}; };
    return {shape(p.lifetime), shape(p.inv_mass), shape(p.radius),           shape(p.restitution),
            shape(p.rotation), shape(p.size),     shape(p.angular_velocity), shape(p.color)};
}

// Every column as long as x, an optional one empty when it is not stored.
// Returns whether the columns can be read side by side.
bool check_sizes(Checker& c, const ParticleState& p, const std::string& path) {
    const std::size_t n = p.x.size();
    bool same_sizes = true;
    auto same = [&](std::size_t size, const char* name) {
        if (size == n) return;
        same_sizes = false;
        c.fail(path + "." + name, "must have as many values as x",
               std::to_string(size) + " values for " + std::to_string(n) + " particles");
    };
    same(p.y.size(), "y"), same(p.z.size(), "z"), same(p.vx.size(), "vx"), same(p.vy.size(), "vy");
    same(p.vz.size(), "vz"), same(p.birth_time.size(), "birth_time"), same(p.id.size(), "id");
    const auto optional = optional_columns(p);
    for (int k = 0; k < kOptional; ++k) {
        if (optional[k].stored) {
            same(optional[k].size, kOptionalNames[k]);
        } else if (optional[k].size != 0) {
            same_sizes = false;
            c.fail(path + "." + kOptionalNames[k], "must be empty when not stored",
                   std::to_string(optional[k].size) + " values");
        }
    }
    return same_sizes;
}

// The kernels read a stored column for every particle and the constant
// otherwise, and spawning writes a column only where the desc makes the value
// random: the two must agree, as desc_sync keeps them.
void check_stored(Checker& c, const ParticleState& p, const EmitterDesc& active, const std::string& path) {
    const bool wanted[kOptional] = {stores_lifetime(active),
                                    stores_inv_mass(active),
                                    stores_radius(active),
                                    stores_restitution(active),
                                    detail::stores_rotation(active),
                                    detail::stores_size(active),
                                    detail::stores_angular_velocity(active),
                                    detail::stores_color(active)};
    const auto optional = optional_columns(p);
    for (int k = 0; k < kOptional; ++k) {
        if (optional[k].stored == wanted[k]) continue;
        // The first four follow random values, version 7's their modules.
        const bool v7 = k >= 4;
        c.fail(path + "." + kOptionalNames[k],
               wanted[k] ? (v7 ? "must be stored: the active desc enables it"
                               : "must be stored: the active desc makes it random")
                         : (v7 ? "must not be stored: the active desc leaves it off"
                               : "must not be stored: the active desc fixes it"),
               optional[k].stored ? "stored" : "not stored");
    }
}

// Spawn ids are the random stream's positions: below next_spawn (while it
// fits an id) and each particle's own. The pool is usually in spawn order,
// which is checked without a copy; a reordered one is sorted first.
void check_ids(Checker& c, const std::vector<std::uint32_t>& id, std::uint64_t next_spawn, const std::string& path) {
    if (next_spawn <= 0xFFFFFFFFull) {
        c.column(path, id, "must be < next_spawn (" + std::to_string(next_spawn) + ")",
                 [&](std::uint32_t v) { return v >= next_spawn; });
    }
    if (std::adjacent_find(id.begin(), id.end(), std::greater_equal<>{}) == id.end()) return;
    std::vector<std::uint32_t> sorted = id;
    std::sort(sorted.begin(), sorted.end());
    const auto twin = std::adjacent_find(sorted.begin(), sorted.end());
    if (twin == sorted.end()) return;
    const auto at = static_cast<std::size_t>(std::find(id.begin(), id.end(), *twin) - id.begin());
    const auto again = static_cast<std::size_t>(std::find(id.begin() + at + 1, id.end(), *twin) - id.begin());
    c.fail(path + "[" + std::to_string(again) + "]", "must be unique",
           std::to_string(*twin) + ", also at [" + std::to_string(at) + "]");
}

void check_values(Checker& c, const EmitterState& e, const std::string& path) {
    const ParticleState& p = e.particles;
    auto not_finite = [](float v) { return !std::isfinite(v); };
    const char* names[] = {"x", "y", "z", "vx", "vy", "vz"};
    const std::vector<float>* columns[] = {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz};
    const std::string within =
        "must be finite and in [-" + format(kMaxStateMagnitude) + ", " + format(kMaxStateMagnitude) + "]";
    for (int k = 0; k < 6; ++k) {
        c.column(path + "." + names[k], *columns[k], within,
                 [](float v) { return !(std::isfinite(v) && std::fabs(v) <= kMaxStateMagnitude); });
    }
    // A particle is born at the clock of the update that spawned it, rounded
    // to float; the clock only moves on. (A broken clock is reported alone.)
    if (std::isfinite(e.clock) && e.clock >= 0.0) {
        const float now = static_cast<float>(e.clock);
        c.column(path + ".birth_time", p.birth_time, "must be in [0, clock " + format(now) + "]",
                 [now](float v) { return !(v >= 0.0f && v <= now); });
    }
    // inf is a lifetime: the particles alive when an infinite lifetime turned
    // random keep it.
    c.column(path + ".lifetime", p.lifetime.values, "must be > 0", [](float v) { return !(v > 0.0f); });
    c.column(path + ".inv_mass", p.inv_mass.values, "must be finite and >= 0",
             [](float v) { return !(std::isfinite(v) && v >= 0.0f); });
    c.column(path + ".radius", p.radius.values, "must be finite and >= 0",
             [](float v) { return !(std::isfinite(v) && v >= 0.0f); });
    c.column(path + ".restitution", p.restitution.values, "must be finite", not_finite);
    c.column(path + ".rotation", p.rotation.values, "must be finite", not_finite);
    c.column(path + ".angular_velocity", p.angular_velocity.values, "must be finite", not_finite);
    c.column(path + ".size", p.size.values, "must be finite and > 0",
             [](float v) { return !(std::isfinite(v) && v > 0.0f); });
    check_ids(c, p.id, e.next_spawn, path + ".id");
}

// `active_valid`: the particles are measured against the active desc only
// when it is valid; otherwise its own problems are the ones to fix.
void check_particles(Checker& c, const EmitterState& e, bool active_valid, const std::string& path) {
    const ParticleState& p = e.particles;
    const std::size_t n = p.x.size();
    if (!check_sizes(c, p, path)) return;
    if (!e.has_active && n > 0) {
        c.fail(path, "must be empty while no desc is active (none was ever valid)", std::to_string(n) + " particles");
    }
    if (e.has_active && active_valid) {
        check_stored(c, p, e.active, path);
        if (n > e.active.spawning.max_particles) {
            c.fail(path, "must not exceed active.spawning.max_particles",
                   std::to_string(n) + " > " + std::to_string(e.active.spawning.max_particles));
        }
    }
    check_values(c, e, path);
}

void check_emitter(Checker& c, const EmitterState& e, std::uint64_t next_ordinal, const std::string& path) {
    if (e.desc == nullptr) c.fail(path + ".desc", "must not be null", "null");
    // The active desc is simulated as it is, without the validation a live
    // edit goes through, so an invalid one is refused here.
    bool active_valid = true;
    if (e.has_active) {
        std::vector<Problem> active = validate(e.active, path + ".active");
        active_valid = active.empty();
        c.append(std::move(active));
    }
    if (e.ordinal >= next_ordinal) {
        c.fail(path + ".ordinal", "must be < next_ordinal (" + std::to_string(next_ordinal) + ")",
               std::to_string(e.ordinal));
    }
    if (static_cast<unsigned>(e.state) > static_cast<unsigned>(PlaybackState::paused)) {
        c.fail(path + ".state", "must be stopped, playing or paused", std::to_string(static_cast<unsigned>(e.state)));
    }
    check_time(c, path + ".clock", e.clock);
    // What is owed of a flow particle: a fraction, a hair below 0 after rounding.
    if (!(e.flow_carry > -1.0 && e.flow_carry < 1.0))
        c.fail(path + ".flow_carry", "must be in (-1, 1)", format(e.flow_carry));
    c.transform(path + ".transform", e.transform);
    c.finite(path + ".velocity", e.velocity);
    check_particles(c, e, active_valid, path + ".particles");
}

}  // namespace

std::vector<Problem> validate(const WorldState& state, const std::string& prefix) {
    Checker c;
    const std::string root = prefix.empty() ? "" : prefix + ".";
    check_time(c, root + "accumulator", state.accumulator);
    for (std::size_t k = 0; k < state.emitters.size(); ++k) {
        check_emitter(c, state.emitters[k], state.next_ordinal, root + "emitters[" + std::to_string(k) + "]");
    }
    for (std::size_t k = 0; k < state.colliders.size(); ++k) {
        const std::string path = root + "colliders[" + std::to_string(k) + "]";
        c.transform(path + ".from", state.colliders[k].from);
        c.transform(path + ".to", state.colliders[k].to);
    }
    return c.take();
}

}  // namespace mote
