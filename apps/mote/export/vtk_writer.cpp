#include "vtk_writer.hpp"

#include <cmath>
#include <functional>

namespace mote::cli::exporting {
namespace {

// The title is one line of at most 256 characters: the frame, then as much
// of the emitters' index-to-name map as fits.
std::string title(const Frame& frame) {
    std::string text = "mote frame " + std::to_string(frame.frame) + " time ";
    append_number(text, static_cast<float>(frame.time));
    text += " s; lifetime -1 is infinite; emitters";
    for (std::size_t k = 0; k < frame.emitters.size(); ++k) {
        const std::string entry = " " + std::to_string(k) + "=" + one_line(frame.emitters[k].name);
        if (text.size() + entry.size() > 252) {
            text += " ...";
            break;
        }
        text += entry;
    }
    return text;
}

// One line per particle of every emitter, in order.
void each_row(const Frame& frame, const std::function<void(std::size_t emitter, const Row&)>& f) {
    for (std::size_t k = 0; k < frame.emitters.size(); ++k) {
        const ParticleView& view = frame.emitters[k].view;
        for (std::size_t i = 0; i < view.size(); ++i) f(k, row(view, i));
    }
}

void scalars(std::string& out, const Frame& frame, const char* name, const char* type,
             const std::function<void(std::string&, std::size_t, const Row&)>& value) {
    out += "SCALARS ";
    out += name;
    out += ' ';
    out += type;
    out += " 1\nLOOKUP_TABLE default\n";
    each_row(frame, [&](std::size_t k, const Row& r) {
        value(out, k, r);
        out += '\n';
    });
}

// "x y z\n": one point or vector of a VTK block.
void append_line(std::string& out, vec3 v) {
    append_number(out, v.x);
    out += ' ';
    append_number(out, v.y);
    out += ' ';
    append_number(out, v.z);
    out += '\n';
}

}  // namespace

std::string write_vtk(const Frame& frame) {
    const std::string n = std::to_string(frame.size());
    std::string out = "# vtk DataFile Version 3.0\n" + title(frame) + "\nASCII\nDATASET POLYDATA\n";
    out.reserve(out.size() + frame.size() * 128);
    out += "POINTS " + n + " float\n";
    each_row(frame, [&](std::size_t, const Row& r) { append_line(out, r.position); });
    out += "VERTICES " + n + " " + std::to_string(2 * frame.size()) + "\n";
    for (std::uint64_t i = 0; i < frame.size(); ++i) {
        out += "1 ";
        append_number(out, i);
        out += '\n';
    }
    out += "POINT_DATA " + n + "\nVECTORS velocity float\n";
    each_row(frame, [&](std::size_t, const Row& r) { append_line(out, r.velocity); });
    scalars(out, frame, "age", "float", [](std::string& o, std::size_t, const Row& r) { append_number(o, r.age); });
    scalars(out, frame, "lifetime", "float", [](std::string& o, std::size_t, const Row& r) {
        append_number(o, std::isinf(r.lifetime) ? -1.0f : r.lifetime);
    });
    scalars(out, frame, "radius", "float",
            [](std::string& o, std::size_t, const Row& r) { append_number(o, r.radius); });
    scalars(out, frame, "emitter", "int",
            [](std::string& o, std::size_t k, const Row&) { append_number(o, std::uint64_t{k}); });
    scalars(out, frame, "id", "unsigned_int",
            [](std::string& o, std::size_t, const Row& r) { append_number(o, std::uint64_t{r.id}); });
    return out;
}

}  // namespace mote::cli::exporting
