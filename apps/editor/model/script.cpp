#include "script.hpp"

#include <charconv>
#include <sstream>

namespace mote::editor {
namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r");
    return s.substr(first, last - first + 1);
}

struct Verb {
    std::string_view name;
    ScriptCommand::Kind kind;
    enum class Argument { none, count, seconds, text, optional_text } argument;
};

constexpr Verb kVerbs[] = {
    {"play", ScriptCommand::Kind::play, Verb::Argument::none},
    {"pause", ScriptCommand::Kind::pause, Verb::Argument::none},
    {"stop", ScriptCommand::Kind::stop, Verb::Argument::none},
    {"frames", ScriptCommand::Kind::frames, Verb::Argument::count},
    {"seek", ScriptCommand::Kind::seek, Verb::Argument::seconds},
    {"select", ScriptCommand::Kind::select, Verb::Argument::text},
    {"screenshot", ScriptCommand::Kind::screenshot, Verb::Argument::text},
    {"save", ScriptCommand::Kind::save, Verb::Argument::optional_text},
    {"open", ScriptCommand::Kind::open, Verb::Argument::text},
    {"undo", ScriptCommand::Kind::undo, Verb::Argument::none},
    {"redo", ScriptCommand::Kind::redo, Verb::Argument::none},
    {"quit", ScriptCommand::Kind::quit, Verb::Argument::none},
    {"add_collider", ScriptCommand::Kind::add_collider, Verb::Argument::text},
    {"select_collider", ScriptCommand::Kind::select_collider, Verb::Argument::text},
    {"edit_collider", ScriptCommand::Kind::edit_collider, Verb::Argument::text},
    {"duplicate_collider", ScriptCommand::Kind::duplicate_collider, Verb::Argument::none},
    {"delete_collider", ScriptCommand::Kind::delete_collider, Verb::Argument::none},
};

// Parses one command; returns the rule it breaks, empty when fine.
std::string parse_one(std::string_view text, ScriptCommand& out) {
    const auto space = text.find_first_of(" \t");
    const std::string_view name = text.substr(0, space);
    const std::string_view argument = space == std::string_view::npos ? std::string_view{} : trim(text.substr(space));
    for (const Verb& verb : kVerbs) {
        if (verb.name != name) continue;
        out = ScriptCommand{verb.kind, 0, 0.0, {}};
        switch (verb.argument) {
            case Verb::Argument::none: return argument.empty() ? "" : "takes no argument";
            case Verb::Argument::count: {
                const auto [end, error] =
                    std::from_chars(argument.data(), argument.data() + argument.size(), out.count);
                if (argument.empty() || error != std::errc{} || end != argument.data() + argument.size() ||
                    out.count == 0) {
                    return "expects a whole number of frames > 0";
                }
                return "";
            }
            case Verb::Argument::seconds: {
                std::istringstream in{std::string(argument)};
                in >> out.seconds;
                if (argument.empty() || in.fail() || !in.eof() || !(out.seconds >= 0.0)) return "expects seconds >= 0";
                return "";
            }
            case Verb::Argument::text:
                if (argument.empty()) return "expects an argument";
                out.text = argument;
                return "";
            case Verb::Argument::optional_text: out.text = argument; return "";
        }
    }
    return "is not a command (play, pause, stop, frames N, seek S, select NAME, screenshot FILE, save [FILE], "
           "open FILE, undo, redo, quit, add_collider SHAPE, select_collider NAME, edit_collider FIELD VALUE, "
           "duplicate_collider, delete_collider)";
}

}  // namespace

ParsedScript parse_script(std::string_view text) {
    ParsedScript result;
    std::size_t index = 0;
    while (!text.empty()) {
        const auto end = text.find_first_of(";\n");
        const std::string_view piece = trim(text.substr(0, end));
        text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
        if (piece.empty()) continue;
        ++index;
        ScriptCommand command{ScriptCommand::Kind::quit, 0, 0.0, {}};
        const std::string rule = parse_one(piece, command);
        if (!rule.empty()) {
            result.commands.clear();
            result.error = "command " + std::to_string(index) + " \"" + std::string(piece) + "\": " + rule;
            return result;
        }
        result.commands.push_back(std::move(command));
    }
    return result;
}

std::string describe(const ScriptCommand& command) {
    for (const Verb& verb : kVerbs) {
        if (verb.kind != command.kind) continue;
        std::string text(verb.name);
        switch (verb.argument) {
            case Verb::Argument::count: text += " " + std::to_string(command.count); break;
            case Verb::Argument::seconds: {
                std::ostringstream out;
                out << command.seconds;
                text += " " + out.str();
                break;
            }
            case Verb::Argument::text:
            case Verb::Argument::optional_text:
                if (!command.text.empty()) text += " " + command.text;
                break;
            case Verb::Argument::none: break;
        }
        return text;
    }
    return "?";
}

}  // namespace mote::editor
