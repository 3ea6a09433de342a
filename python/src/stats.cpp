// What an instance did in the last step: its stats (EmitterStats, with the
// phases' times) and its gameplay events, copied into Python objects (they
// are small, and a copy stays true after the next step).

#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "errors.hpp"
#include "py_types.hpp"

namespace nb = nanobind;

namespace mote::python {
namespace {

nb::tuple tuple3(vec3 v) { return nb::make_tuple(v.x, v.y, v.z); }

// A world object's place in the scene's list (as `mote run --events` names
// colliders and volumes); -1 for one the scene did not make.
template <typename Id>
int index_of(const std::vector<Id>& ids, Id id) {
    const auto found = std::find(ids.begin(), ids.end(), id);
    return found == ids.end() ? -1 : static_cast<int>(found - ids.begin());
}

/// A particle meeting a world collider (`collider` set) or another particle
/// (a contact: `other_emitter` and `other_particle` set).
struct PyHit {
    HitEvent event;
    int collider = -1;
};
struct PyDeath {
    DeathEvent event;
    int volume = -1;
};
struct PyTrigger {
    TriggerEvent event;
    int volume = -1;
};
struct PyEvents {
    std::vector<PyHit> hits, contacts;
    std::vector<PyDeath> deaths;
    std::vector<PyTrigger> triggers;
    std::uint32_t hits_dropped = 0, deaths_dropped = 0, triggers_dropped = 0;
};

PyEvents events_of(const PyWorld& w, nb::handle emitter) {
    const EmitterEvents e = w.world().events(w.resolve(emitter, "World.events"));
    PyEvents out;
    for (const HitEvent& h : e.hits) {
        if (h.other_particle != kNoParticle) {
            out.contacts.push_back({h, -1});
        } else {
            out.hits.push_back({h, index_of(w.built.colliders, h.collider)});
        }
    }
    for (const DeathEvent& d : e.deaths) {
        out.deaths.push_back({d, d.cause == DeathCause::kill_volume ? index_of(w.built.volumes, d.volume) : -1});
    }
    for (const TriggerEvent& t : e.triggers) out.triggers.push_back({t, index_of(w.built.volumes, t.volume)});
    out.hits_dropped = e.hits_dropped;
    out.deaths_dropped = e.deaths_dropped;
    out.triggers_dropped = e.triggers_dropped;
    return out;
}

void bind_stat_classes(nb::module_& m) {
    nb::class_<PhaseTimes>(m, "PhaseTimes", "wall-clock time of each phase over the last step's updates (ms)")
        .def_ro("spawn_ms", &PhaseTimes::spawn_ms)
        .def_ro("integrate_ms", &PhaseTimes::integrate_ms)
        .def_ro("collide_ms", &PhaseTimes::collide_ms)
        .def_ro("boundary_ms", &PhaseTimes::boundary_ms)
        .def_ro("compact_ms", &PhaseTimes::compact_ms)
        .def_ro("stats_ms", &PhaseTimes::stats_ms)
        .def_prop_ro("total_ms", &PhaseTimes::total_ms);
    nb::class_<EmitterStats>(m, "EmitterStats", "what an instance did in the last step (mote/stats.hpp)")
        .def_prop_ro("state", [](const EmitterStats& s) { return std::string(to_string(s.state)); })
        .def_ro("alive", &EmitterStats::alive)
        .def_ro("spawned", &EmitterStats::spawned)
        .def_ro("killed", &EmitterStats::killed)
        .def_ro("total_spawned", &EmitterStats::total_spawned)
        .def_ro("dropped_time", &EmitterStats::dropped_time)
        .def_ro("updates", &EmitterStats::updates)
        .def_ro("inter_collisions", &EmitterStats::inter_collisions)
        .def_ro("boundary_collisions", &EmitterStats::boundary_collisions)
        .def_ro("collider_hits", &EmitterStats::collider_hits)
        .def_ro("substeps", &EmitterStats::substeps)
        .def_ro("safe_closing_speed", &EmitterStats::safe_closing_speed)
        .def_ro("max_distance", &EmitterStats::max_distance)
        .def_ro("max_speed", &EmitterStats::max_speed)
        .def_prop_ro("bounds",
                     [](const EmitterStats& s) { return nb::make_tuple(tuple3(s.bounds.min), tuple3(s.bounds.max)); })
        .def_ro("total_time", &EmitterStats::total_time)
        .def_ro("emitting", &EmitterStats::emitting)
        .def_prop_ro("parent_position", [](const EmitterStats& s) { return tuple3(s.parent_position); })
        .def_prop_ro("parent_velocity", [](const EmitterStats& s) { return tuple3(s.parent_velocity); })
        .def_ro("phases", &EmitterStats::phases);
}

void bind_event_classes(nb::module_& m) {
    nb::class_<PyHit>(m, "HitEvent", "a particle meeting a world collider, or (a contact) another particle")
        .def_prop_ro("position", [](const PyHit& h) { return tuple3(h.event.position); })
        .def_prop_ro("normal", [](const PyHit& h) { return tuple3(h.event.normal); })
        .def_prop_ro("normal_speed", [](const PyHit& h) { return h.event.normal_speed; })
        .def_prop_ro("impulse", [](const PyHit& h) { return h.event.impulse; })
        .def_prop_ro("time", [](const PyHit& h) { return h.event.time; })
        .def_prop_ro("emitter", [](const PyHit& h) { return h.event.emitter; })
        .def_prop_ro("particle", [](const PyHit& h) { return h.event.particle; })
        .def_ro("collider", &PyHit::collider, "the scene collider's index; -1 for a contact")
        .def_prop_ro("other_emitter", [](const PyHit& h) { return h.event.other_emitter; })
        .def_prop_ro("other_particle", [](const PyHit& h) -> nb::object {
            if (h.event.other_particle == kNoParticle) return nb::none();
            return nb::int_(h.event.other_particle);
        });
    nb::class_<PyDeath>(m, "DeathEvent")
        .def_prop_ro("position", [](const PyDeath& d) { return tuple3(d.event.position); })
        .def_prop_ro("velocity", [](const PyDeath& d) { return tuple3(d.event.velocity); })
        .def_prop_ro("time", [](const PyDeath& d) { return d.event.time; })
        .def_prop_ro("emitter", [](const PyDeath& d) { return d.event.emitter; })
        .def_prop_ro("particle", [](const PyDeath& d) { return d.event.particle; })
        .def_prop_ro("cause", [](const PyDeath& d) { return std::string(to_string(d.event.cause)); })
        .def_ro("volume", &PyDeath::volume, "kill_volume: the scene volume's index; otherwise -1");
    nb::class_<PyTrigger>(m, "TriggerEvent")
        .def_prop_ro("position", [](const PyTrigger& t) { return tuple3(t.event.position); })
        .def_prop_ro("time", [](const PyTrigger& t) { return t.event.time; })
        .def_prop_ro("emitter", [](const PyTrigger& t) { return t.event.emitter; })
        .def_prop_ro("particle", [](const PyTrigger& t) { return t.event.particle; })
        .def_ro("volume", &PyTrigger::volume)
        .def_prop_ro("change", [](const PyTrigger& t) { return std::string(to_string(t.event.change)); });
    nb::class_<PyEvents>(m, "Events", "an instance's events of the last step, as its `events` block asks")
        .def_ro("hits", &PyEvents::hits)
        .def_ro("contacts", &PyEvents::contacts)
        .def_ro("deaths", &PyEvents::deaths)
        .def_ro("triggers", &PyEvents::triggers)
        .def_ro("hits_dropped", &PyEvents::hits_dropped, "hits and contacts over the capacity this step")
        .def_ro("deaths_dropped", &PyEvents::deaths_dropped)
        .def_ro("triggers_dropped", &PyEvents::triggers_dropped);
}

}  // namespace

void bind_stats(nb::module_& m, WorldClass& world) {
    bind_stat_classes(m);
    bind_event_classes(m);
    world
        .def(
            "stats", [](const PyWorld& w, nb::handle e) { return w.world().stats(w.resolve(e, "World.stats")); },
            nb::arg("emitter"), "a copy of the instance's stats of the last step")
        .def("events", &events_of, nb::arg("emitter"), "a copy of the instance's events of the last step")
        .def(
            "energy",
            [](const PyWorld& w, nb::handle e) {
                const EnergyStats s = energy_stats(w.world(), w.resolve(e, "World.energy"));
                return nb::make_tuple(s.kinetic, s.potential);
            },
            nb::arg("emitter"), "(kinetic, potential) energy of the instance's particles (unit: J)");
}

}  // namespace mote::python
