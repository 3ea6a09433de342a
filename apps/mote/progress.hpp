#pragma once
// How far a long run is, on stderr so that stdout stays the result (--json):
// a live bar on a terminal, a plain line every two seconds in a log.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace mote::cli {

class Progress {
public:
    enum class Style {
        none,   ///< nothing
        bar,    ///< one line redrawn in place: frame, particles alive, ms per step, time left
        lines,  ///< "mote run: frame 120/600, ..." about every 2 s of wall time
    };
    /// "auto" (a bar when stderr is a terminal, lines otherwise), "bar", "lines" or "none".
    static Style choose(std::string_view option);

    Progress(Style style, std::string command, std::int64_t total_frames);

    /// After each frame: `done` of the total, particles alive, that frame's time.
    void update(std::int64_t done, std::uint64_t alive, double frame_ms);
    /// The bar's last state and a line break; nothing for the other styles.
    void finish();

private:
    using Clock = std::chrono::steady_clock;
    void draw(std::int64_t done, std::uint64_t alive);

    Style style_;
    std::string command_;
    std::int64_t total_;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_draw_ = start_;
    double window_ms_ = 0.0;  // frame times since the last draw
    std::int64_t window_frames_ = 0;
    double shown_ms_ = 0.0;  // the ms per step shown: the last window's mean
    std::int64_t done_ = 0;
    std::uint64_t alive_ = 0;
};

}  // namespace mote::cli
