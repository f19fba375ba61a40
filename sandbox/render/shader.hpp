#pragma once
// GLSL programs loaded from files in shaders/. A missing file or a compile/link failure throws
// ShaderError whose message names the file and carries the driver's info log.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace matrvo::render {

class ShaderError : public std::runtime_error {
  public:
    ShaderError(const std::string& file, const std::string& reason)
        : std::runtime_error(file + ": " + reason), file_(file) {}
    const std::string& file() const { return file_; }

  private:
    std::string file_;
};

// The directory holding the shipped shaders (MATRVO_SHADERS_DIR, or $MATRVO_SHADERS_DIR).
std::filesystem::path default_shader_dir();

// Compiles `dir/name.vert` and `dir/name.frag` and links them. Returns the GL program id.
unsigned load_program(const std::filesystem::path& dir, const std::string& name);

// Same from explicit files (used by tests to exercise the error paths).
unsigned load_program_files(const std::filesystem::path& vert, const std::filesystem::path& frag);

}  // namespace matrvo::render
