#include "svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mote::bench {
namespace {

std::string number(double v) {
    char buffer[32];
    if (v >= 1e6)
        std::snprintf(buffer, sizeof buffer, "%.1fM", v / 1e6);
    else if (v >= 1e3)
        std::snprintf(buffer, sizeof buffer, "%.0fK", v / 1e3);
    else
        std::snprintf(buffer, sizeof buffer, "%.0f", v);
    return buffer;
}

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}

}  // namespace

std::string testing_grounds_svg(const std::vector<GroundResult>& results, const std::string& title) {
    const int width = 960, height = 480, left = 70, right = 20, top = 50, bottom = 130;
    const double plot_w = width - left - right, plot_h = height - top - bottom;
    const double lo = 2.0, hi = 8.0;  // log10 of 100 .. 100M
    auto y_of = [&](double count) {
        const double l = std::clamp(std::log10(std::max(count, 1.0)), lo, hi);
        return top + plot_h * (1.0 - (l - lo) / (hi - lo));
    };
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
        << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
    svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">" << escape(title)
        << "</text>\n";
    for (int e = 2; e <= 8; ++e) {
        const double y = y_of(std::pow(10.0, e));
        svg << "<line x1=\"" << left << "\" x2=\"" << width - right << "\" y1=\"" << y << "\" y2=\"" << y
            << "\" stroke=\"#ddd\"/>\n";
        svg << "<text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << number(std::pow(10.0, e))
            << "</text>\n";
    }
    const double slot = plot_w / double(std::max<std::size_t>(results.size(), 1));
    for (std::size_t k = 0; k < results.size(); ++k) {
        const GroundResult& r = results[k];
        const double x = left + slot * double(k);
        const double bar = slot * 0.36;
        const double y_mote = y_of(r.particles), y_thesis = y_of(r.thesis_particles);
        svg << "<rect x=\"" << x + slot * 0.1 << "\" y=\"" << y_thesis << "\" width=\"" << bar << "\" height=\""
            << top + plot_h - y_thesis << "\" fill=\"#bbb\"/>\n";
        svg << "<rect x=\"" << x + slot * 0.1 + bar << "\" y=\"" << y_mote << "\" width=\"" << bar << "\" height=\""
            << top + plot_h - y_mote << "\" fill=\"#2a6fb0\"/>\n";
        svg << "<text x=\"" << x + slot * 0.1 + 1.5 * bar << "\" y=\"" << y_mote - 4
            << "\" text-anchor=\"middle\" font-size=\"10\">" << number(r.particles) << "</text>\n";
        const double label_x = x + slot / 2, label_y = top + plot_h + 10;
        svg << "<text transform=\"translate(" << label_x << "," << label_y << ") rotate(40)\">"
            << escape(std::to_string(r.id) + " " + (r.inter_collisions ? "inter " : "no-inter ") + r.collider + " " +
                      r.boundary)
            << "</text>\n";
    }
    svg << "<rect x=\"" << width - 250 << "\" y=\"36\" width=\"12\" height=\"12\" fill=\"#bbb\"/><text x=\""
        << width - 232 << "\" y=\"46\">thesis (Table 9, release)</text>\n";
    svg << "<rect x=\"" << width - 250 << "\" y=\"54\" width=\"12\" height=\"12\" fill=\"#2a6fb0\"/><text x=\""
        << width - 232 << "\" y=\"64\">Mote</text>\n";
    svg << "</svg>\n";
    return svg.str();
}

}  // namespace mote::bench
