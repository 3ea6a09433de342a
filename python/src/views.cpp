// Particle columns as numpy arrays without a copy: read-only 1-D views of
// the World's own storage, with the Python World as their owner so that the
// world outlives every array. A view shows the column as it is until the
// next call that changes the world (a step, a restore, creating or
// destroying an instance); after a step that grew a pool it may point at
// freed memory, so take views again after each step (ParticleView's rule).

#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstdint>
#include <string>

#include "bindings.hpp"
#include "errors.hpp"
#include "py_types.hpp"

namespace nb = nanobind;

namespace mote::python {
namespace {

using FloatView = nb::ndarray<nb::numpy, const float, nb::ndim<1>>;
using IdView = nb::ndarray<nb::numpy, const std::uint32_t, nb::ndim<1>>;

/// A column by name: a stored span, or (lifetime and radius) a constant.
struct Column {
    std::span<const float> floats;
    std::span<const std::uint32_t> ids;
    bool is_id = false;
    bool is_constant = false;
    float constant = 0.0f;
};

const char* const kColumns[] = {"x", "y", "z", "vx", "vy", "vz", "birth_time", "lifetime", "radius", "id"};

Column column(const ParticleView& v, const std::string& name) {
    const auto optional = [](const FloatColumn& c) {
        return Column{.floats = c.values, .is_constant = c.is_constant(), .constant = c.constant};
    };
    if (name == "x") return {.floats = v.x};
    if (name == "y") return {.floats = v.y};
    if (name == "z") return {.floats = v.z};
    if (name == "vx") return {.floats = v.vx};
    if (name == "vy") return {.floats = v.vy};
    if (name == "vz") return {.floats = v.vz};
    if (name == "birth_time") return {.floats = v.birth_time};
    if (name == "lifetime") return optional(v.lifetime);
    if (name == "radius") return optional(v.radius);
    if (name == "id") return {.ids = v.id, .is_id = true};
    std::string known;
    for (const char* c : kColumns) known += (known.empty() ? "" : ", ") + std::string(c);
    throw UsageError("World.column: no column '" + name + "' (" + known + ")");
}

// The view, or for a constant column the constant (the Python side
// broadcasts it to the particle count without storing it n times).
nb::object column_view(PyWorld& w, nb::handle emitter, const std::string& name) {
    const ParticleView v = w.world().particles(w.resolve(emitter, "World.column"));
    const Column c = column(v, name);
    nb::handle owner = nb::find(&w);
    if (c.is_constant) return nb::float_(c.constant);
    if (c.is_id) return nb::cast(IdView(c.ids.data(), {c.ids.size()}, owner));
    return nb::cast(FloatView(c.floats.data(), {c.floats.size()}, owner));
}

std::uintptr_t column_address(PyWorld& w, nb::handle emitter, const std::string& name) {
    const Column c = column(w.world().particles(w.resolve(emitter, "World._column_address")), name);
    return c.is_id ? reinterpret_cast<std::uintptr_t>(c.ids.data()) : reinterpret_cast<std::uintptr_t>(c.floats.data());
}

nb::dict frame_of(PyWorld& w, nb::handle emitter) {
    const ParticleView v = w.world().particles(w.resolve(emitter, "World.particles"));
    nb::dict d;
    d["size"] = v.size();
    d["time"] = v.time;
    d["space"] = v.space == SimulationSpace::local ? "local" : "global";
    const vec3 p = v.transform.position;
    const quat q = v.transform.orientation;
    d["position"] = nb::make_tuple(p.x, p.y, p.z);
    d["orientation"] = nb::make_tuple(q.w, q.x, q.y, q.z);
    return d;
}

}  // namespace

void bind_views(WorldClass& world) {
    const std::vector<std::string> names(std::begin(kColumns), std::end(kColumns));
    world.attr("COLUMNS") = nb::cast(names);
    world.def("_column", &column_view, nb::arg("emitter"), nb::arg("name"))
        .def("_column_address", &column_address, nb::arg("emitter"), nb::arg("name"),
             "the C++ column's data pointer, for the zero-copy tests")
        .def("_frame", &frame_of, nb::arg("emitter"));
}

}  // namespace mote::python
