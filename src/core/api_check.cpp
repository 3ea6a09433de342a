#include "api_check.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mote/check.hpp"

namespace mote {
namespace {

std::atomic<CheckHandler> g_handler{nullptr};

}  // namespace

CheckHandler set_check_handler(CheckHandler handler) { return g_handler.exchange(handler); }

namespace detail {

void check_failed(const char* condition, const char* message, const char* file, int line) {
    const std::string text = std::string(message) + " (" + condition + " at " + file + ":" + std::to_string(line) + ")";
    if (CheckHandler handler = g_handler.load()) handler(text.c_str());
    std::fprintf(stderr, "mote: %s\n", text.c_str());
    std::abort();
}

}  // namespace detail
}  // namespace mote
