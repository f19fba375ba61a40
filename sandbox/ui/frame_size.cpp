#include "ui/frame_size.hpp"

#include <cstdio>

#include "geometry/input_error.hpp"

namespace matrvo::ui {

std::pair<int, int> parse_frame_size(const std::string& text, const std::string& option) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
        throw InputError("", option, "expected WxH, e.g. 1280x720, got '" + text + "'");
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
        throw InputError("", option, "width and height must be within 16..8192, got '" + text + "'");
    return {w, h};
}

}  // namespace matrvo::ui
