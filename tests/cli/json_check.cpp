// json_check FILE: exit status 0 when FILE holds exactly one JSON object or
// array (whitespace around it allowed), 1 otherwise with the reason on
// stderr. nlohmann::json::parse rejects anything after the document, which
// CMake's string(JSON) ignores: check_command.cmake runs this on stdout.

#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: json_check FILE\n";
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) {
        std::cerr << "json_check: cannot open " << argv[1] << "\n";
        return 2;
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
        const nlohmann::json j = nlohmann::json::parse(text);
        if (!j.is_object() && !j.is_array()) {
            std::cerr << "json_check: the document is a " << j.type_name() << ", not an object or an array\n";
            return 1;
        }
    } catch (const nlohmann::json::parse_error& e) {
        std::cerr << "json_check: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
