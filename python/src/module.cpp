// _mote: the C++ half of the `mote` Python package (python/mote re-exports it).

#include "mote/version.hpp"

#include "bindings.hpp"
#include "py_types.hpp"

NB_MODULE(_mote, m) {
    using namespace mote::python;
    m.doc() = "Mote particle engine (C++ core through nanobind); use the `mote` package";
    // The libraries' version (project(VERSION)), which pyproject.toml reads too.
    m.attr("__version__") = nanobind::str(mote::kVersion.data(), mote::kVersion.size());
    bind_errors(m);
    bind_scene(m);
    WorldClass world = bind_world(m);
    bind_views(world);
    bind_stats(m, world);
    bind_snapshots(m, world);
    bind_render(m);
}
