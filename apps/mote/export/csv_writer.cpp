#include "csv_writer.hpp"

namespace mote::cli::exporting {
namespace {

// Quoted, with quotes doubled, only when the name needs it.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

}  // namespace

std::string write_csv(const Frame& frame) {
    std::string out = "emitter,id,x,y,z,vx,vy,vz,age,lifetime,radius\n";
    out.reserve(out.size() + frame.size() * 96);
    for (const EmitterParticles& e : frame.emitters) {
        const std::string name = csv_field(e.name);
        for (std::size_t i = 0; i < e.view.size(); ++i) {
            const Row r = row(e.view, i);
            out += name;
            out += ',';
            append_number(out, std::uint64_t{r.id});
            for (const float v : {r.position.x, r.position.y, r.position.z, r.velocity.x, r.velocity.y, r.velocity.z,
                                  r.age, r.lifetime, r.radius}) {
                out += ',';
                append_number(out, v);
            }
            out += '\n';
        }
    }
    return out;
}

}  // namespace mote::cli::exporting
