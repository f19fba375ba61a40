#pragma once
// Where the sandbox finds its shipped data, one home for the CLI commands and the front end:
// the assets (shapes/, scenarios/, sessions/) and the editor's shaders. In order: the directory
// in $MATRVO_ASSETS_DIR (or $MATRVO_SHADERS_DIR) when set; the install tree's when the
// executable runs from one (`cmake --install`: <prefix>/bin/sandbox finds
// <prefix>/share/matrvo, the relative path MATRVO_INSTALL_DATA_FROM_BIN); else the source tree's
// (MATRVO_ASSETS_DIR, MATRVO_SHADERS_DIR). All three are compile definitions of the sandbox
// targets.
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace matrvo {

// <prefix>/share/matrvo beside the running executable's <prefix>/bin, or empty when the
// executable is not in an install tree (a build tree has no such directory).
inline std::filesystem::path installed_data_dir() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    const std::filesystem::path data =
        (exe.parent_path() / MATRVO_INSTALL_DATA_FROM_BIN).lexically_normal();
    return std::filesystem::is_directory(data / "shapes", ec) ? data : std::filesystem::path();
}

inline std::filesystem::path shipped_assets_dir() {
    if (const char* env = std::getenv("MATRVO_ASSETS_DIR"); env && *env) return env;
    if (std::filesystem::path d = installed_data_dir(); !d.empty()) return d;
    return MATRVO_ASSETS_DIR;
}

// The shape library scenarios name their shapes from when they give no shapes_dir of their own.
inline std::filesystem::path shipped_shapes_dir() {
    return shipped_assets_dir() / "shapes";
}

inline std::filesystem::path shipped_shaders_dir() {
    if (const char* env = std::getenv("MATRVO_SHADERS_DIR"); env && *env) return env;
    if (std::filesystem::path d = installed_data_dir(); !d.empty()) return d / "shaders";
    return MATRVO_SHADERS_DIR;
}

}  // namespace matrvo
