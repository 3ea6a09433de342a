#include "gl_objects.hpp"

#include <string>

namespace mote::render::gl {
namespace {

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
    return log;
}

std::string program_log(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
    return log;
}

GLuint compile(GLenum stage, const char* source, const char* more, const char* name, std::string& error) {
    const GLuint shader = glCreateShader(stage);
    const char* sources[] = {source, more};
    glShaderSource(shader, more != nullptr ? 2 : 1, sources, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        error = std::string(name) + (stage == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                " shader does not compile:\n" + shader_log(shader);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

}  // namespace

Program link_program(const char* name, const char* vertex_source, const char* fragment_source, std::string& error) {
    return link_program(name, vertex_source, fragment_source, nullptr, error);
}

Program link_program(const char* name, const char* vertex_source, const char* fragment_source,
                     const char* fragment_functions, std::string& error) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, nullptr, name, error);
    if (vs == 0) return {};
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source, fragment_functions, name, error);
    if (fs == 0) {
        glDeleteShader(vs);
        return {};
    }
    Program program(glCreateProgram());
    glAttachShader(program.get(), vs);
    glAttachShader(program.get(), fs);
    glLinkProgram(program.get());
    glDeleteShader(vs);  // flagged; freed with the program
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        error = std::string(name) + " program does not link:\n" + program_log(program.get());
        return {};
    }
    return program;
}

}  // namespace mote::render::gl
