#pragma once
// The pieces of the _mote module, one per job; module.cpp calls them in
// order (a class must be bound before a later signature names it). The
// World's methods are spread over world.cpp, views.cpp, stats.cpp and
// snapshots.cpp, each adding its own to the one class.

#include <nanobind/nanobind.h>

namespace mote::python {

struct PyWorld;
using WorldClass = nanobind::class_<PyWorld>;

void bind_errors(nanobind::module_& m);
void bind_scene(nanobind::module_& m);
WorldClass bind_world(nanobind::module_& m);
void bind_views(WorldClass& world);
void bind_stats(nanobind::module_& m, WorldClass& world);
void bind_snapshots(nanobind::module_& m, WorldClass& world);
void bind_render(nanobind::module_& m);

}  // namespace mote::python
