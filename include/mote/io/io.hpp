#pragma once
/// The whole public API of mote::io, Mote's file formats.

#include "mote/io/angles.hpp"
#include "mote/io/diagnostic.hpp"
#include "mote/io/emitter_file.hpp"
#include "mote/io/format.hpp"
#include "mote/io/hash.hpp"
#include "mote/io/limits.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/save.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/io/snapshot_file.hpp"
#include "mote/io/trace_file.hpp"
