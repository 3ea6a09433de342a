#pragma once
// Checks of the host's use of the API (a stale handle, a negative dt). They
// are programmer errors, reported through a handler that defaults to printing
// the message and aborting; a host can install its own.

namespace mote::detail {

[[noreturn]] void check_failed(const char* condition, const char* message, const char* file, int line);

}  // namespace mote::detail

#define MOTE_CHECK(condition, message)                                                           \
    do {                                                                                         \
        if (!(condition)) ::mote::detail::check_failed(#condition, message, __FILE__, __LINE__); \
    } while (false)
