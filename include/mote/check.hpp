#pragma once
/// Misuse of the API (a stale EmitterId, a negative or non-finite dt) is a
/// programmer error. Mote reports it to a handler; the default prints the
/// message to stderr and aborts. A host may install one that logs and throws.

namespace mote {

/// Called with a message such as "World::stats: invalid EmitterId". It must not
/// return normally (throw, abort or longjmp); if it does, Mote aborts.
using CheckHandler = void (*)(const char* message);

/// Installs `handler` (null restores the default) and returns the previous one.
CheckHandler set_check_handler(CheckHandler handler);

}  // namespace mote
