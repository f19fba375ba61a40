#pragma once
// Where the sandbox finds its shipped data, one home for the CLI commands and the front end:
// the assets (shapes/, scenarios/, sessions/) in $MATRVO_ASSETS_DIR and the editor's shaders in
// $MATRVO_SHADERS_DIR when those are set, else the source tree's (the compile definitions
// MATRVO_ASSETS_DIR and MATRVO_SHADERS_DIR of the sandbox targets).
#include <cstdlib>
#include <filesystem>

namespace matrvo {

inline std::filesystem::path shipped_assets_dir() {
    if (const char* env = std::getenv("MATRVO_ASSETS_DIR"); env && *env) return env;
    return MATRVO_ASSETS_DIR;
}

// The shape library scenarios name their shapes from when they give no shapes_dir of their own.
inline std::filesystem::path shipped_shapes_dir() {
    return shipped_assets_dir() / "shapes";
}

inline std::filesystem::path shipped_shaders_dir() {
    if (const char* env = std::getenv("MATRVO_SHADERS_DIR"); env && *env) return env;
    return MATRVO_SHADERS_DIR;
}

}  // namespace matrvo
