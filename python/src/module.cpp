// _mote: the C++ half of the `mote` Python package (python/mote re-exports it).

#include "bindings.hpp"
#include "py_types.hpp"

NB_MODULE(_mote, m) {
    using namespace mote::python;
    m.doc() = "Mote particle engine (C++ core through nanobind); use the `mote` package";
    bind_errors(m);
    bind_scene(m);
    WorldClass world = bind_world(m);
    bind_views(world);
    bind_stats(m, world);
    bind_snapshots(m, world);
    bind_render(m);
}
