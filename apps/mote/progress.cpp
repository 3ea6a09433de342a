#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace mote::cli {
namespace {

constexpr std::chrono::milliseconds kBarInterval{100};
constexpr std::chrono::seconds kLineInterval{2};
constexpr int kBarWidth = 24;

// "0:42" or "1:02:03".
std::string clock_text(double seconds) {
    const long s = std::max(0L, static_cast<long>(seconds + 0.5));
    char text[32];
    if (s >= 3600) {
        std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    } else {
        std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
    }
    return text;
}

}  // namespace

Progress::Style Progress::choose(std::string_view option) {
    if (option == "bar") return Style::bar;
    if (option == "lines") return Style::lines;
    if (option == "none") return Style::none;
    return isatty(STDERR_FILENO) ? Style::bar : Style::lines;
}

Progress::Progress(Style style, std::string command, std::int64_t total_frames)
    : style_(style), command_(std::move(command)), total_(std::max<std::int64_t>(1, total_frames)) {}

void Progress::update(std::int64_t done, std::uint64_t alive, double frame_ms) {
    if (style_ == Style::none) return;
    done_ = done;
    alive_ = alive;
    window_ms_ += frame_ms;
    ++window_frames_;
    const Clock::time_point now = Clock::now();
    const auto interval = style_ == Style::bar ? std::chrono::duration_cast<Clock::duration>(kBarInterval)
                                               : std::chrono::duration_cast<Clock::duration>(kLineInterval);
    if (now - last_draw_ < interval) return;
    last_draw_ = now;
    shown_ms_ = window_ms_ / double(window_frames_);
    window_ms_ = 0.0;
    window_frames_ = 0;
    draw(done, alive);
}

void Progress::draw(std::int64_t done, std::uint64_t alive) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = done > 0 ? elapsed / double(done) * double(total_ - done) : 0.0;
    const long long d = done, t = total_;
    const unsigned long long a = alive;
    if (style_ == Style::bar) {
        const int filled = static_cast<int>(kBarWidth * done / total_);
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.append(static_cast<std::size_t>(kBarWidth - filled), '.');
        // \r returns to the line's start; \033[K clears what a longer line left.
        std::fprintf(stderr, "\r[%s] frame %lld/%lld  %llu alive  %.2f ms/step  %s left\033[K", bar.c_str(), d, t, a,
                     shown_ms_, clock_text(left).c_str());
    } else {
        std::fprintf(stderr, "mote %s: frame %lld/%lld, %llu alive, %.2f ms/step, %s left\n", command_.c_str(), d, t, a,
                     shown_ms_, clock_text(left).c_str());
    }
    std::fflush(stderr);
}

void Progress::finish() {
    if (style_ != Style::bar) return;
    if (window_frames_ > 0) shown_ms_ = window_ms_ / double(window_frames_);
    draw(done_, alive_);
    std::fputc('\n', stderr);
    std::fflush(stderr);
}

}  // namespace mote::cli
