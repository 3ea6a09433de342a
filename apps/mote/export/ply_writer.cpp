#include "ply_writer.hpp"

#include <cmath>

namespace mote::cli::exporting {

std::string write_ply(const Frame& frame) {
    std::string out = "ply\nformat ascii 1.0\ncomment written by mote export\n";
    out += "comment frame " + std::to_string(frame.frame) + ", time ";
    append_number(out, static_cast<float>(frame.time));
    out += " s; positions in metres, world space; lifetime -1 is infinite\n";
    for (std::size_t k = 0; k < frame.emitters.size(); ++k) {
        out += "comment emitter " + std::to_string(k) + " " + one_line(frame.emitters[k].name) + "\n";
    }
    out += "element vertex " + std::to_string(frame.size()) + "\n";
    for (const char* p : {"x", "y", "z", "vx", "vy", "vz", "age", "lifetime", "radius"}) {
        out += "property float ";
        out += p;
        out += '\n';
    }
    out += "property int emitter\nproperty uint id\nend_header\n";
    out.reserve(out.size() + frame.size() * 96);
    for (std::size_t k = 0; k < frame.emitters.size(); ++k) {
        const ParticleView& view = frame.emitters[k].view;
        for (std::size_t i = 0; i < view.size(); ++i) {
            const Row r = row(view, i);
            const float lifetime = std::isinf(r.lifetime) ? -1.0f : r.lifetime;
            bool first = true;
            for (const float v : {r.position.x, r.position.y, r.position.z, r.velocity.x, r.velocity.y, r.velocity.z,
                                  r.age, lifetime, r.radius}) {
                if (!first) out += ' ';
                first = false;
                append_number(out, v);
            }
            out += ' ';
            append_number(out, std::uint64_t{k});
            out += ' ';
            append_number(out, std::uint64_t{r.id});
            out += '\n';
        }
    }
    return out;
}

}  // namespace mote::cli::exporting
