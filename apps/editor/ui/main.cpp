// mote-editor [FILE] [--script "play; frames 120; screenshot out.png; quit"] [--size WxH] [--tab NAME]

#include <charconv>
#include <iostream>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "app.hpp"
#include "script.hpp"

namespace {

/// "1280x720" into its two numbers, each 64 .. 16384.
bool parse_size(const std::string& text, int& width, int& height) {
    const auto x = text.find('x');
    if (x == std::string::npos) return false;
    const char* begin = text.data();
    const char* end = begin + text.size();
    const auto [w_end, w_error] = std::from_chars(begin, begin + x, width);
    const auto [h_end, h_error] = std::from_chars(begin + x + 1, end, height);
    if (w_error != std::errc{} || h_error != std::errc{} || w_end != begin + x || h_end != end) return false;
    return width >= 64 && height >= 64 && width <= 16384 && height <= 16384;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"mote-editor: author, play and tune Mote emitters and scenes"};
    std::string file;
    std::string script;
    std::string size = "1280x800";
    app.add_option("FILE", file, "A scene or emitter file to open, JSON or binary");
    CLI::Option* script_option =
        app.add_option("--script", script,
                       "Commands run one per frame, separated by ';': play, pause, stop, frames N, seek S, "
                       "select NAME, screenshot FILE.png, save [FILE], open FILE, undo, redo, quit");
    app.add_option("--size", size, "Window size in pixels")->capture_default_str()->type_name("WxH");
    const std::map<std::string, int> tabs{{"spawning", 0}, {"status", 1}, {"physics", 2}, {"render", 3}};
    int tab = 0;
    app.add_option("--tab", tab, "The emitter workspace's tab shown first")
        ->transform(CLI::CheckedTransformer(tabs, CLI::ignore_case).description(""))
        ->type_name("spawning|status|physics|render");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;  // bad usage is exit status 2
    }

    mote::editor::ui::AppOptions options;
    options.file = file;
    options.workspace_tab = tab;
    if (!parse_size(size, options.width, options.height)) {
        std::cerr << "mote-editor: --size must be WxH, each 64 .. 16384, e.g. 1280x720 (got \"" << size << "\")\n";
        return 2;
    }
    if (*script_option) {
        mote::editor::ParsedScript parsed = mote::editor::parse_script(script);
        if (!parsed.ok()) {
            std::cerr << "mote-editor: --script: " << parsed.error << "\n";
            return 2;
        }
        options.script = std::move(parsed.commands);
    }
    return mote::editor::ui::run_app(options);
}
