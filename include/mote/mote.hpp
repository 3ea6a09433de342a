#pragma once
/// The whole public API of the simulation core.

#include "mote/check.hpp"
#include "mote/diagnostics.hpp"
#include "mote/emitter_desc.hpp"
#include "mote/events.hpp"
#include "mote/math.hpp"
#include "mote/particles.hpp"
#include "mote/scene.hpp"
#include "mote/stats.hpp"
#include "mote/tasks.hpp"
#include "mote/thread_pool.hpp"
#include "mote/trace.hpp"
#include "mote/validate.hpp"
#include "mote/value.hpp"
#include "mote/volume.hpp"
#include "mote/world.hpp"
#include "mote/world_state.hpp"
