#include "render/shader.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "shipped_dirs.hpp"

namespace matrvo::render {
namespace {

std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ShaderError(file.string(), "cannot open shader file");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (ss.str().empty()) throw ShaderError(file.string(), "shader file is empty");
    return ss.str();
}

GLuint compile(GLenum kind, const std::filesystem::path& file) {
    const std::string src = read_text(file);
    const GLuint s = glCreateShader(kind);
    const char* p = src.c_str();
    glShaderSource(s, 1, &p, nullptr);
    glCompileShader(s);
    GLint ok = GL_FALSE;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint len = 0;
        glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
        glGetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
        glDeleteShader(s);
        throw ShaderError(file.string(), std::string("GLSL compile failed: ") + log.data());
    }
    return s;
}

}  // namespace

std::filesystem::path default_shader_dir() {
    return shipped_shaders_dir();
}

unsigned load_program_files(const std::filesystem::path& vert, const std::filesystem::path& frag) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vert);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, frag);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    const GLuint prog = glCreateProgram();
    glAttachShader(prog, vs);
    glAttachShader(prog, fs);
    glLinkProgram(prog);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint len = 0;
        glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
        glGetProgramInfoLog(prog, static_cast<GLsizei>(log.size()), nullptr, log.data());
        glDeleteProgram(prog);
        throw ShaderError(vert.string() + " + " + frag.string(),
                          std::string("GLSL link failed: ") + log.data());
    }
    return prog;
}

unsigned load_program(const std::filesystem::path& dir, const std::string& name) {
    return load_program_files(dir / (name + ".vert"), dir / (name + ".frag"));
}

}  // namespace matrvo::render
